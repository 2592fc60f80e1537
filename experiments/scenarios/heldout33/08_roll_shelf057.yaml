# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 08_roll_shelf057
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/08_roll.stl, mass: 0.483, xy: [0.465, -0.056], yaw: 5.371, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.566, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.3}
method: ellipsoid
