# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 05_roll_shelf050
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/05_roll.stl, mass: 0.36, xy: [0.456, 0.112], yaw: 5.049, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.505, depth: 0.45, width: 0.6, clearance: 0.306, distance: 0.299}
method: ellipsoid
