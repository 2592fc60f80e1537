# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 04_box_shelf094
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/04_box.obj, mass: 0.217, xy: [0.532, 0.018], yaw: 3.039, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.943, depth: 0.45, width: 0.6, clearance: 0.284, distance: 0.326}
method: ellipsoid
