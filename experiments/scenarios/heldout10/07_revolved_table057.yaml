# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 07_revolved_table057
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/07_revolved.obj, mass: 0.283, xy: [0.413, -0.211], yaw: 0.746, max_regions: 3}
environment: {kind: table, height: 0.575, distance: 0.315}
method: ellipsoid
