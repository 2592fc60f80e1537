# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 18_roll_table097
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/18_roll.obj, mass: 0.842, xy: [0.478, -0.236], yaw: 1.253, max_regions: 1}
environment: {kind: table, height: 0.966, distance: 0.299}
method: ellipsoid
