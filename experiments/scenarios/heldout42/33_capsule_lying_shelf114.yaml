# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 33_capsule_lying_shelf114
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/33_capsule_lying.obj, mass: 0.149, xy: [0.486, -0.115], yaw: 3.801, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.14, depth: 0.45, width: 0.6, clearance: 0.314, distance: 0.291}
method: ellipsoid
