# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 22_roll_table052
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/22_roll.stl, mass: 0.169, xy: [0.531, -0.168], yaw: 1.141, max_regions: 1}
environment: {kind: table, height: 0.523, distance: 0.325}
method: ellipsoid
