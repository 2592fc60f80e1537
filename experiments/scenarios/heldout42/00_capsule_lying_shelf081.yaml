# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 00_capsule_lying_shelf081
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/00_capsule_lying.obj, mass: 0.08, xy: [0.475, 0.058], yaw: 0.347, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.809, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.368}
method: ellipsoid
