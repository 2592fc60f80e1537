# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 25_box_shelf064
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/25_box.obj, mass: 0.167, xy: [0.451, 0.075], yaw: 5.967, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.639, depth: 0.45, width: 0.6, clearance: 0.306, distance: 0.296}
method: ellipsoid
