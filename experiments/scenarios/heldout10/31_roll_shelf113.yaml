# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 31_roll_shelf113
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/31_roll.obj, mass: 0.208, xy: [0.526, 0.024], yaw: 1.947, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.134, depth: 0.45, width: 0.6, clearance: 0.286, distance: 0.318}
method: ellipsoid
