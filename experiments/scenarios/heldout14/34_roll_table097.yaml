# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 34_roll_table097
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/34_roll.obj, mass: 0.187, xy: [0.442, -0.113], yaw: 2.323, max_regions: 1}
environment: {kind: table, height: 0.967, distance: 0.287}
method: ellipsoid
