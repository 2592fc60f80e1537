# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 25_ellipsoid_shelf104
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/25_ellipsoid.obj, mass: 0.259, xy: [0.495, -0.164], yaw: 3.121, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.04, depth: 0.45, width: 0.6, clearance: 0.3, distance: 0.282}
method: ellipsoid
