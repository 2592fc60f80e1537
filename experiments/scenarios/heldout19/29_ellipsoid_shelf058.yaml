# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 29_ellipsoid_shelf058
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/29_ellipsoid.stl, mass: 0.136, xy: [0.456, -0.16], yaw: 2.021, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.578, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.352}
method: ellipsoid
