# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 03_roll_shelf074
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/03_roll.obj, mass: 0.114, xy: [0.443, 0.023], yaw: 3.495, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.737, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.321}
method: ellipsoid
