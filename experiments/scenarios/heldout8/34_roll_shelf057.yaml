# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 34_roll_shelf057
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/34_roll.obj, mass: 0.064, xy: [0.461, 0.035], yaw: 2.712, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.575, depth: 0.45, width: 0.6, clearance: 0.282, distance: 0.36}
method: ellipsoid
