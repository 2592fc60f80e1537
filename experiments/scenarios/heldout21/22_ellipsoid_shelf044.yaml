# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 22_ellipsoid_shelf044
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/22_ellipsoid.obj, mass: 0.216, xy: [0.49, 0.049], yaw: 3.306, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.438, depth: 0.45, width: 0.6, clearance: 0.284, distance: 0.295}
method: ellipsoid
