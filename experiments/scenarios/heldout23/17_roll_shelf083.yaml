# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 17_roll_shelf083
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/17_roll.stl, mass: 0.03, xy: [0.53, -0.13], yaw: 5.784, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.834, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.29}
method: ellipsoid
