# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 33_ring_table104
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/33_ring.obj, mass: 0.045, xy: [0.424, 0.095], yaw: 1.513, max_regions: 1}
environment: {kind: table, height: 1.044, distance: 0.282}
method: ellipsoid
