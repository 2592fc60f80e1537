# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 36_box_shelf044
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/36_box.obj, mass: 0.11, xy: [0.441, 0.023], yaw: 4.135, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.44, depth: 0.45, width: 0.6, clearance: 0.282, distance: 0.301}
method: ellipsoid
