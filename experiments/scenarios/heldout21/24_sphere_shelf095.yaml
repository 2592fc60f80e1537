# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 24_sphere_shelf095
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/24_sphere.obj, mass: 0.077, xy: [0.434, 0.117], yaw: 4.692, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.948, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.335}
method: ellipsoid
