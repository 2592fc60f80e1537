# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 29_box_shelf078
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/29_box.obj, mass: 0.267, xy: [0.507, -0.024], yaw: 0.386, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.782, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.349}
method: ellipsoid
