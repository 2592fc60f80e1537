# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 09_sphere_shelf067
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/09_sphere.obj, mass: 0.397, xy: [0.534, -0.098], yaw: 1.691, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.666, depth: 0.45, width: 0.6, clearance: 0.311, distance: 0.303}
method: ellipsoid
