# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 18_sphere_shelf066
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/18_sphere.obj, mass: 0.236, xy: [0.438, -0.096], yaw: 3.013, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.66, depth: 0.45, width: 0.6, clearance: 0.29, distance: 0.335}
method: ellipsoid
