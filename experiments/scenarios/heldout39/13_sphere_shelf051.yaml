# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 13_sphere_shelf051
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/13_sphere.stl, mass: 0.084, xy: [0.48, -0.189], yaw: 3.327, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.514, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.33}
method: ellipsoid
