# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 17_roll_table049
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/17_roll.obj, mass: 0.304, xy: [0.543, -0.15], yaw: 2.61, max_regions: 1}
environment: {kind: table, height: 0.491, distance: 0.287}
method: ellipsoid
