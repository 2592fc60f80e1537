# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 28_sphere_shelf094
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/28_sphere.stl, mass: 0.404, xy: [0.455, -0.189], yaw: 1.25, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.937, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.371}
method: ellipsoid
