# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 23_sphere_shelf052
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/23_sphere.obj, mass: 0.299, xy: [0.516, 0.065], yaw: 2.185, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.52, depth: 0.45, width: 0.6, clearance: 0.297, distance: 0.322}
method: ellipsoid
