# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 04_roll_shelf094
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/04_roll.obj, mass: 0.092, xy: [0.493, -0.105], yaw: 2.153, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.942, depth: 0.45, width: 0.6, clearance: 0.306, distance: 0.29}
method: ellipsoid
