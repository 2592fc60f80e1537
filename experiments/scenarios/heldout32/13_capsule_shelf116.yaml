# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 13_capsule_shelf116
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/13_capsule.stl, mass: 0.131, xy: [0.436, -0.084], yaw: 4.311, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.165, depth: 0.45, width: 0.6, clearance: 0.318, distance: 0.367}
method: ellipsoid
