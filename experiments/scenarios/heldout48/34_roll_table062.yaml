# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 34_roll_table062
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/34_roll.stl, mass: 0.11, xy: [0.463, 0.139], yaw: 1.613, max_regions: 1}
environment: {kind: table, height: 0.625, distance: 0.281}
method: ellipsoid
