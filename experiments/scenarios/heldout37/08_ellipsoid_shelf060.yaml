# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 08_ellipsoid_shelf060
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/08_ellipsoid.obj, mass: 0.194, xy: [0.508, -0.015], yaw: 3.12, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.605, depth: 0.45, width: 0.6, clearance: 0.283, distance: 0.291}
method: ellipsoid
