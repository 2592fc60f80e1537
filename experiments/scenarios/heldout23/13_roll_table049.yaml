# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 13_roll_table049
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/13_roll.stl, mass: 0.245, xy: [0.496, -0.234], yaw: 6.082, max_regions: 1}
environment: {kind: table, height: 0.488, distance: 0.285}
method: ellipsoid
