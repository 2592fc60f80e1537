# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 21_roll_shelf114
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/21_roll.stl, mass: 0.355, xy: [0.423, -0.161], yaw: 4.673, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.136, depth: 0.45, width: 0.6, clearance: 0.293, distance: 0.308}
method: ellipsoid
