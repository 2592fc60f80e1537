# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 16_roll_shelf097
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/16_roll.obj, mass: 0.442, xy: [0.539, -0.102], yaw: 5.079, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.974, depth: 0.45, width: 0.6, clearance: 0.304, distance: 0.317}
method: ellipsoid
