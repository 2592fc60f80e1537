# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 34_roll_shelf053
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/34_roll.obj, mass: 0.125, xy: [0.526, 0.049], yaw: 5.967, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.534, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.318}
method: ellipsoid
