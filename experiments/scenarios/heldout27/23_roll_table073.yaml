# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 23_roll_table073
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/23_roll.stl, mass: 0.311, xy: [0.515, -0.058], yaw: 3.733, max_regions: 1}
environment: {kind: table, height: 0.728, distance: 0.284}
method: ellipsoid
