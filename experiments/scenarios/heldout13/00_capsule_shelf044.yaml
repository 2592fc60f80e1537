# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 00_capsule_shelf044
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/00_capsule.obj, mass: 0.19, xy: [0.504, -0.23], yaw: 4.346, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.435, depth: 0.45, width: 0.6, clearance: 0.312, distance: 0.298}
method: ellipsoid
