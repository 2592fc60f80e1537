# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 29_capsule_shelf111
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/29_capsule.obj, mass: 0.241, xy: [0.527, -0.186], yaw: 5.278, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.107, depth: 0.45, width: 0.6, clearance: 0.292, distance: 0.309}
method: ellipsoid
