# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 04_sphere_shelf050
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/04_sphere.stl, mass: 0.137, xy: [0.516, -0.101], yaw: 2.337, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.498, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.348}
method: ellipsoid
