# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 34_sphere_shelf118
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/34_sphere.obj, mass: 0.384, xy: [0.472, -0.077], yaw: 5.41, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.181, depth: 0.45, width: 0.6, clearance: 0.292, distance: 0.365}
method: ellipsoid
