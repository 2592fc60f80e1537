# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 15_roll_shelf044
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/15_roll.obj, mass: 0.388, xy: [0.513, 0.061], yaw: 5.86, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.435, depth: 0.45, width: 0.6, clearance: 0.301, distance: 0.29}
method: ellipsoid
