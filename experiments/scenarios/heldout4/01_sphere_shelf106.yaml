# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 01_sphere_shelf106
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/01_sphere.stl, mass: 0.033, xy: [0.493, 0.028], yaw: 1.494, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.058, depth: 0.45, width: 0.6, clearance: 0.291, distance: 0.335}
method: ellipsoid
