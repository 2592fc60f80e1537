# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 30_capsule_lying_shelf114
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/30_capsule_lying.obj, mass: 0.178, xy: [0.468, 0.105], yaw: 2.241, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.136, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.311}
method: ellipsoid
