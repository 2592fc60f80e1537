# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 30_sphere_shelf064
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/30_sphere.stl, mass: 0.056, xy: [0.528, 0.042], yaw: 5.519, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.64, depth: 0.45, width: 0.6, clearance: 0.282, distance: 0.342}
method: ellipsoid
