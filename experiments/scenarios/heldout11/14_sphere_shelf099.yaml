# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 14_sphere_shelf099
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/14_sphere.obj, mass: 0.262, xy: [0.527, 0.072], yaw: 5.604, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.994, depth: 0.45, width: 0.6, clearance: 0.286, distance: 0.376}
method: ellipsoid
