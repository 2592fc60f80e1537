# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 24_sphere_shelf065
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/24_sphere.stl, mass: 0.407, xy: [0.459, -0.176], yaw: 1.928, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.647, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.296}
method: ellipsoid
