# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 00_sphere_shelf106
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/00_sphere.obj, mass: 0.3, xy: [0.447, 0.017], yaw: 1.88, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.064, depth: 0.45, width: 0.6, clearance: 0.319, distance: 0.358}
method: ellipsoid
