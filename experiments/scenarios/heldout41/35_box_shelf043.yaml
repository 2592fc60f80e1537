# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 35_box_shelf043
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/35_box.obj, mass: 0.274, xy: [0.475, 0.111], yaw: 2.408, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.431, depth: 0.45, width: 0.6, clearance: 0.301, distance: 0.34}
method: ellipsoid
