# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 34_ellipsoid_shelf091
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/34_ellipsoid.obj, mass: 0.1, xy: [0.507, -0.115], yaw: 3.309, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.907, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.331}
method: ellipsoid
