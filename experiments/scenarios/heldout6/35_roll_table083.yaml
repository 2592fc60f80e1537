# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 35_roll_table083
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/35_roll.obj, mass: 0.096, xy: [0.53, 0.04], yaw: 0.325, max_regions: 1}
environment: {kind: table, height: 0.829, distance: 0.312}
method: ellipsoid
