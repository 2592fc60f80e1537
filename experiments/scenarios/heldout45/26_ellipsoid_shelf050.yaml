# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 26_ellipsoid_shelf050
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/26_ellipsoid.stl, mass: 0.167, xy: [0.528, 0.094], yaw: 3.235, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.503, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.319}
method: ellipsoid
