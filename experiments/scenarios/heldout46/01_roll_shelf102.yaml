# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 01_roll_shelf102
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/01_roll.obj, mass: 0.061, xy: [0.497, 0.083], yaw: 4.87, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.024, depth: 0.45, width: 0.6, clearance: 0.282, distance: 0.378}
method: ellipsoid
