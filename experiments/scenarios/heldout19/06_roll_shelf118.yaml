# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 06_roll_shelf118
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/06_roll.obj, mass: 0.221, xy: [0.446, 0.019], yaw: 1.12, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.183, depth: 0.45, width: 0.6, clearance: 0.318, distance: 0.28}
method: ellipsoid
