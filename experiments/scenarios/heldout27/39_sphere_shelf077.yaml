# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 39_sphere_shelf077
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/39_sphere.stl, mass: 0.067, xy: [0.479, -0.117], yaw: 3.319, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.768, depth: 0.45, width: 0.6, clearance: 0.318, distance: 0.281}
method: ellipsoid
