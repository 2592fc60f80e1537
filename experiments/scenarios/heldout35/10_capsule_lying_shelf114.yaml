# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 10_capsule_lying_shelf114
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/10_capsule_lying.stl, mass: 0.235, xy: [0.55, 0.114], yaw: 4.895, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.135, depth: 0.45, width: 0.6, clearance: 0.299, distance: 0.303}
method: ellipsoid
