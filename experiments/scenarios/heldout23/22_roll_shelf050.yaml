# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 22_roll_shelf050
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/22_roll.obj, mass: 0.056, xy: [0.435, -0.001], yaw: 5.701, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.504, depth: 0.45, width: 0.6, clearance: 0.316, distance: 0.296}
method: ellipsoid
