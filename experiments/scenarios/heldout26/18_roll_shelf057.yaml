# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 18_roll_shelf057
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/18_roll.stl, mass: 0.334, xy: [0.474, -0.1], yaw: 3.224, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.566, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.352}
method: ellipsoid
