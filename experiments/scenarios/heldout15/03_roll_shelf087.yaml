# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 03_roll_shelf087
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/03_roll.stl, mass: 0.335, xy: [0.535, 0.106], yaw: 0.938, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.866, depth: 0.45, width: 0.6, clearance: 0.302, distance: 0.358}
method: ellipsoid
