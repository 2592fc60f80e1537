# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 13_roll_shelf049
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/13_roll.stl, mass: 0.262, xy: [0.466, -0.078], yaw: 3.341, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.49, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.341}
method: ellipsoid
