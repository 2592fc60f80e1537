# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 31_roll_table049
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/31_roll.stl, mass: 0.105, xy: [0.458, -0.049], yaw: 4.356, max_regions: 1}
environment: {kind: table, height: 0.494, distance: 0.335}
method: ellipsoid
