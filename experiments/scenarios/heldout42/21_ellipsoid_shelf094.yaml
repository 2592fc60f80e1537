# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 21_ellipsoid_shelf094
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/21_ellipsoid.obj, mass: 0.094, xy: [0.441, -0.136], yaw: 0.232, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.939, depth: 0.45, width: 0.6, clearance: 0.319, distance: 0.307}
method: ellipsoid
