# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 31_capsule_shelf051
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/31_capsule.obj, mass: 0.267, xy: [0.413, -0.226], yaw: 3.989, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.506, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.341}
method: ellipsoid
