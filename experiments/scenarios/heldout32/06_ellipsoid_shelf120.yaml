# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 06_ellipsoid_shelf120
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/06_ellipsoid.obj, mass: 0.113, xy: [0.483, 0.072], yaw: 1.009, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.196, depth: 0.45, width: 0.6, clearance: 0.287, distance: 0.291}
method: ellipsoid
