# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 18_roll_table058
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/18_roll.stl, mass: 0.402, xy: [0.548, -0.246], yaw: 3.247, max_regions: 1}
environment: {kind: table, height: 0.582, distance: 0.353}
method: ellipsoid
