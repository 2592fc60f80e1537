# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 22_roll_shelf058
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/22_roll.obj, mass: 0.309, xy: [0.413, -0.073], yaw: 2.515, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.581, depth: 0.45, width: 0.6, clearance: 0.283, distance: 0.291}
method: ellipsoid
