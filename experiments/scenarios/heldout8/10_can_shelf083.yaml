# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 10_can_shelf083
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/10_can.obj, mass: 0.137, xy: [0.455, -0.072], yaw: 4.766, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.834, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.363}
method: ellipsoid
