# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 15_box_shelf049
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/15_box.stl, mass: 0.336, xy: [0.499, -0.005], yaw: 5.21, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.486, depth: 0.45, width: 0.6, clearance: 0.299, distance: 0.364}
method: ellipsoid
