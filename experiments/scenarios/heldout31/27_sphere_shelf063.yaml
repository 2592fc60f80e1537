# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 27_sphere_shelf063
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/27_sphere.stl, mass: 0.143, xy: [0.464, 0.08], yaw: 5.965, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.634, depth: 0.45, width: 0.6, clearance: 0.316, distance: 0.281}
method: ellipsoid
