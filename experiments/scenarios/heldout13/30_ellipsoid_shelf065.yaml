# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 30_ellipsoid_shelf065
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/30_ellipsoid.stl, mass: 0.057, xy: [0.438, 0.017], yaw: 0.941, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.653, depth: 0.45, width: 0.6, clearance: 0.319, distance: 0.297}
method: ellipsoid
