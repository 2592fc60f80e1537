# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 05_ring_table087
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/05_ring.obj, mass: 0.05, xy: [0.523, -0.294], yaw: 2.507, max_regions: 1}
environment: {kind: table, height: 0.867, distance: 0.306}
method: ellipsoid
