# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 34_prism4_shelf050
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/34_prism4.obj, mass: 0.67, xy: [0.468, 0.068], yaw: 0.306, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.502, depth: 0.45, width: 0.6, clearance: 0.298, distance: 0.29}
method: ellipsoid
