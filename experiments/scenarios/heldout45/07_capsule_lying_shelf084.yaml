# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 07_capsule_lying_shelf084
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/07_capsule_lying.obj, mass: 0.242, xy: [0.48, 0.054], yaw: 0.321, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.841, depth: 0.45, width: 0.6, clearance: 0.299, distance: 0.291}
method: ellipsoid
