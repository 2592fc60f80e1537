# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 35_sphere_shelf060
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/35_sphere.stl, mass: 0.082, xy: [0.444, -0.184], yaw: 5.029, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.605, depth: 0.45, width: 0.6, clearance: 0.311, distance: 0.324}
method: ellipsoid
