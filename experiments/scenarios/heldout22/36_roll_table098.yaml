# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 36_roll_table098
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/36_roll.stl, mass: 0.088, xy: [0.503, -0.037], yaw: 0.179, max_regions: 1}
environment: {kind: table, height: 0.981, distance: 0.325}
method: ellipsoid
