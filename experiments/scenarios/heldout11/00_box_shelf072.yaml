# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 00_box_shelf072
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/00_box.obj, mass: 0.617, xy: [0.498, 0.137], yaw: 1.877, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.719, depth: 0.45, width: 0.6, clearance: 0.3, distance: 0.303}
method: ellipsoid
