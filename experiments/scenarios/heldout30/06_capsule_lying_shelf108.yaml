# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 06_capsule_lying_shelf108
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/06_capsule_lying.obj, mass: 0.674, xy: [0.493, -0.107], yaw: 3.362, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.084, depth: 0.45, width: 0.6, clearance: 0.29, distance: 0.303}
method: ellipsoid
