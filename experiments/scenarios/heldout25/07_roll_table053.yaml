# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 07_roll_table053
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/07_roll.obj, mass: 0.313, xy: [0.519, 0.046], yaw: 3.074, max_regions: 1}
environment: {kind: table, height: 0.526, distance: 0.341}
method: ellipsoid
