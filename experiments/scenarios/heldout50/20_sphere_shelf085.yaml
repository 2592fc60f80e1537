# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 20_sphere_shelf085
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/20_sphere.obj, mass: 0.256, xy: [0.503, -0.094], yaw: 0.197, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.854, depth: 0.45, width: 0.6, clearance: 0.311, distance: 0.349}
method: ellipsoid
