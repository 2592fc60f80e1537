# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 29_ellipsoid_shelf056
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/29_ellipsoid.obj, mass: 0.213, xy: [0.538, 0.088], yaw: 5.093, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.556, depth: 0.45, width: 0.6, clearance: 0.318, distance: 0.283}
method: ellipsoid
