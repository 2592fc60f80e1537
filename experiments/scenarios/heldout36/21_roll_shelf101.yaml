# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 21_roll_shelf101
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/21_roll.stl, mass: 0.192, xy: [0.44, -0.046], yaw: 3.572, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.013, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.284}
method: ellipsoid
