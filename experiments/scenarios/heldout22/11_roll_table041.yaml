# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 11_roll_table041
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/11_roll.obj, mass: 0.557, xy: [0.521, -0.256], yaw: 5.955, max_regions: 1}
environment: {kind: table, height: 0.41, distance: 0.325}
method: ellipsoid
