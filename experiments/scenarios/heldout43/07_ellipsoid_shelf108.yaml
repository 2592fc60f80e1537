# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 07_ellipsoid_shelf108
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/07_ellipsoid.obj, mass: 0.21, xy: [0.458, 0.032], yaw: 5.519, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.085, depth: 0.45, width: 0.6, clearance: 0.299, distance: 0.298}
method: ellipsoid
