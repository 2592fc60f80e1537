# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 02_roll_table074
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/02_roll.stl, mass: 0.4, xy: [0.494, -0.239], yaw: 4.02, max_regions: 1}
environment: {kind: table, height: 0.744, distance: 0.291}
method: ellipsoid
