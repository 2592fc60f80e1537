# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 31_roll_shelf051
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/31_roll.obj, mass: 0.537, xy: [0.534, -0.076], yaw: 3.934, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.512, depth: 0.45, width: 0.6, clearance: 0.299, distance: 0.304}
method: ellipsoid
