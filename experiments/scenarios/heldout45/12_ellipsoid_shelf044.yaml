# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 12_ellipsoid_shelf044
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/12_ellipsoid.stl, mass: 0.182, xy: [0.472, 0.096], yaw: 4.373, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.436, depth: 0.45, width: 0.6, clearance: 0.304, distance: 0.299}
method: ellipsoid
