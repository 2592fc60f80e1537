# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 21_roll_shelf110
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/21_roll.obj, mass: 0.396, xy: [0.434, -0.123], yaw: 5.863, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.099, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.304}
method: ellipsoid
