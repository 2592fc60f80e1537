# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 22_roll_table061
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/22_roll.stl, mass: 0.256, xy: [0.454, 0.101], yaw: 0.751, max_regions: 1}
environment: {kind: table, height: 0.614, distance: 0.293}
method: ellipsoid
