# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 12_can_table057
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/12_can.obj, mass: 0.196, xy: [0.403, 0.072], yaw: 3.146, max_regions: 1}
environment: {kind: table, height: 0.575, distance: 0.306}
method: ellipsoid
