# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 25_box_shelf115
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/25_box.obj, mass: 0.272, xy: [0.489, -0.067], yaw: 0.186, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.154, depth: 0.45, width: 0.6, clearance: 0.309, distance: 0.308}
method: ellipsoid
