# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 34_capsule_shelf068
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/34_capsule.obj, mass: 0.249, xy: [0.5, -0.056], yaw: 5.566, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.68, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.355}
method: ellipsoid
