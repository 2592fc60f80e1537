# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 13_roll_shelf114
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/13_roll.stl, mass: 0.331, xy: [0.531, -0.028], yaw: 6.222, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.142, depth: 0.45, width: 0.6, clearance: 0.284, distance: 0.35}
method: ellipsoid
