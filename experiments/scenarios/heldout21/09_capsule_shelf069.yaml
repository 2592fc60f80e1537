# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 09_capsule_shelf069
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/09_capsule.obj, mass: 0.41, xy: [0.467, -0.089], yaw: 1.745, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.686, depth: 0.45, width: 0.6, clearance: 0.311, distance: 0.297}
method: ellipsoid
