# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 31_box_shelf063
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/31_box.obj, mass: 0.246, xy: [0.43, 0.013], yaw: 3.601, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.626, depth: 0.45, width: 0.6, clearance: 0.287, distance: 0.308}
method: ellipsoid
