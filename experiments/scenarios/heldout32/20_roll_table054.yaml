# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 20_roll_table054
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/20_roll.stl, mass: 0.039, xy: [0.495, -0.299], yaw: 4.569, max_regions: 1}
environment: {kind: table, height: 0.54, distance: 0.291}
method: ellipsoid
