# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 05_prism5_shelf114
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/05_prism5.obj, mass: 0.222, xy: [0.455, -0.134], yaw: 5.876, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.137, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.281}
method: ellipsoid
