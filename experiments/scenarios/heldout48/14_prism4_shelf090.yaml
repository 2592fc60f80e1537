# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 14_prism4_shelf090
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/14_prism4.obj, mass: 0.245, xy: [0.419, 0.077], yaw: 5.126, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.902, depth: 0.45, width: 0.6, clearance: 0.313, distance: 0.299}
method: ellipsoid
