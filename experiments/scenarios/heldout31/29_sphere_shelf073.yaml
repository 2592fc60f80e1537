# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 29_sphere_shelf073
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/29_sphere.stl, mass: 0.101, xy: [0.446, -0.058], yaw: 6.04, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.729, depth: 0.45, width: 0.6, clearance: 0.281, distance: 0.353}
method: ellipsoid
