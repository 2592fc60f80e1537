# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 10_sphere_shelf041
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/10_sphere.stl, mass: 0.092, xy: [0.41, -0.204], yaw: 3.32, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.408, depth: 0.45, width: 0.6, clearance: 0.314, distance: 0.32}
method: ellipsoid
