# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 35_box_shelf083
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/35_box.obj, mass: 0.106, xy: [0.452, 0.077], yaw: 5.075, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.83, depth: 0.45, width: 0.6, clearance: 0.309, distance: 0.304}
method: ellipsoid
