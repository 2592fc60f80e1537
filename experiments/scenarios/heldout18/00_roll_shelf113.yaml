# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 00_roll_shelf113
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/00_roll.obj, mass: 0.135, xy: [0.41, -0.07], yaw: 4.194, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.132, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.299}
method: ellipsoid
