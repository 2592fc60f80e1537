# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 14_roll_shelf062
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/14_roll.obj, mass: 0.631, xy: [0.54, 0.048], yaw: 1.773, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.625, depth: 0.45, width: 0.6, clearance: 0.288, distance: 0.301}
method: ellipsoid
