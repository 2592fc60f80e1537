# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 04_prism4_shelf064
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/04_prism4.obj, mass: 0.035, xy: [0.451, 0.078], yaw: 3.32, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.642, depth: 0.45, width: 0.6, clearance: 0.283, distance: 0.363}
method: ellipsoid
