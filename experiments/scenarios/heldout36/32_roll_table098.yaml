# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 32_roll_table098
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/32_roll.stl, mass: 0.308, xy: [0.549, 0.098], yaw: 1.928, max_regions: 1}
environment: {kind: table, height: 0.978, distance: 0.313}
method: ellipsoid
