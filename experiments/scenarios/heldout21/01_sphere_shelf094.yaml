# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 01_sphere_shelf094
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/01_sphere.obj, mass: 0.184, xy: [0.549, -0.142], yaw: 0.295, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.944, depth: 0.45, width: 0.6, clearance: 0.282, distance: 0.327}
method: ellipsoid
