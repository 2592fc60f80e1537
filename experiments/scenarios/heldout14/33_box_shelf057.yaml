# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 33_box_shelf057
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/33_box.obj, mass: 0.229, xy: [0.417, -0.011], yaw: 5.056, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.569, depth: 0.45, width: 0.6, clearance: 0.283, distance: 0.287}
method: ellipsoid
