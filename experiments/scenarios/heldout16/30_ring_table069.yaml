# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 30_ring_table069
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/30_ring.obj, mass: 0.069, xy: [0.534, -0.26], yaw: 1.062, max_regions: 1}
environment: {kind: table, height: 0.69, distance: 0.357}
method: ellipsoid
