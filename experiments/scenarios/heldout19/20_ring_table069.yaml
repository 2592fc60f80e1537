# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 20_ring_table069
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/20_ring.obj, mass: 0.032, xy: [0.439, -0.011], yaw: 1.077, max_regions: 1}
environment: {kind: table, height: 0.693, distance: 0.328}
method: ellipsoid
