# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 36_capsule_lying_shelf089
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/36_capsule_lying.stl, mass: 0.347, xy: [0.53, -0.11], yaw: 1.845, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.89, depth: 0.45, width: 0.6, clearance: 0.302, distance: 0.306}
method: ellipsoid
