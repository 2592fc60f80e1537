# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 36_roll_shelf119
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/36_roll.obj, mass: 0.111, xy: [0.48, -0.015], yaw: 1.038, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.186, depth: 0.45, width: 0.6, clearance: 0.291, distance: 0.302}
method: ellipsoid
