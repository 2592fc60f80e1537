# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 14_box_shelf107
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/14_box.obj, mass: 0.476, xy: [0.46, 0.133], yaw: 4.674, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.067, depth: 0.45, width: 0.6, clearance: 0.293, distance: 0.335}
method: ellipsoid
