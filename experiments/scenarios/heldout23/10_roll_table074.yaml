# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 10_roll_table074
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/10_roll.obj, mass: 0.415, xy: [0.495, -0.183], yaw: 0.286, max_regions: 1}
environment: {kind: table, height: 0.744, distance: 0.353}
method: ellipsoid
