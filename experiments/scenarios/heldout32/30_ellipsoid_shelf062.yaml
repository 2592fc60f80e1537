# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 30_ellipsoid_shelf062
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/30_ellipsoid.obj, mass: 0.114, xy: [0.498, 0.097], yaw: 4.152, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.621, depth: 0.45, width: 0.6, clearance: 0.293, distance: 0.314}
method: ellipsoid
