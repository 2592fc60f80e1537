# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 19_roll_shelf065
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/19_roll.obj, mass: 0.343, xy: [0.526, -0.137], yaw: 3.966, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.646, depth: 0.45, width: 0.6, clearance: 0.314, distance: 0.291}
method: ellipsoid
