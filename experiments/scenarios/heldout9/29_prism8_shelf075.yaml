# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 29_prism8_shelf075
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/29_prism8.obj, mass: 0.394, xy: [0.507, -0.101], yaw: 0.603, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.746, depth: 0.45, width: 0.6, clearance: 0.291, distance: 0.305}
method: ellipsoid
