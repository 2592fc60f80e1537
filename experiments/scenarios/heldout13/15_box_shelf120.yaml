# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 15_box_shelf120
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/15_box.obj, mass: 0.32, xy: [0.457, -0.067], yaw: 5.77, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.197, depth: 0.45, width: 0.6, clearance: 0.301, distance: 0.344}
method: ellipsoid
