# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 16_sphere_shelf103
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/16_sphere.obj, mass: 0.385, xy: [0.54, -0.031], yaw: 0.362, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.033, depth: 0.45, width: 0.6, clearance: 0.29, distance: 0.344}
method: ellipsoid
