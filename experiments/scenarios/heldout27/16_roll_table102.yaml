# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 16_roll_table102
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/16_roll.obj, mass: 0.184, xy: [0.493, 0.045], yaw: 4.133, max_regions: 1}
environment: {kind: table, height: 1.02, distance: 0.326}
method: ellipsoid
