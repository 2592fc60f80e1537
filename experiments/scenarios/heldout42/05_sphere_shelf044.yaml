# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 05_sphere_shelf044
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/05_sphere.obj, mass: 0.483, xy: [0.459, -0.105], yaw: 6.155, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.435, depth: 0.45, width: 0.6, clearance: 0.311, distance: 0.306}
method: ellipsoid
