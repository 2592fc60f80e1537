# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 21_roll_table102
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/21_roll.obj, mass: 0.086, xy: [0.544, -0.012], yaw: 1.592, max_regions: 1}
environment: {kind: table, height: 1.02, distance: 0.287}
method: ellipsoid
