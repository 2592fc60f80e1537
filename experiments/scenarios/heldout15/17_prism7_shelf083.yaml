# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 17_prism7_shelf083
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/17_prism7.stl, mass: 0.286, xy: [0.438, 0.097], yaw: 6.188, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.829, depth: 0.45, width: 0.6, clearance: 0.318, distance: 0.353}
method: ellipsoid
