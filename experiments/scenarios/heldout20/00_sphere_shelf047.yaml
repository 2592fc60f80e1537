# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 00_sphere_shelf047
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/00_sphere.obj, mass: 0.206, xy: [0.507, -0.116], yaw: 5.925, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.469, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.362}
method: ellipsoid
