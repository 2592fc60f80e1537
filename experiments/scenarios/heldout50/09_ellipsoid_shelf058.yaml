# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 09_ellipsoid_shelf058
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/09_ellipsoid.obj, mass: 0.158, xy: [0.412, 0.027], yaw: 5.048, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.578, depth: 0.45, width: 0.6, clearance: 0.317, distance: 0.293}
method: ellipsoid
