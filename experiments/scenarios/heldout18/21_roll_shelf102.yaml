# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 21_roll_shelf102
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/21_roll.stl, mass: 0.237, xy: [0.534, 0.001], yaw: 1.444, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.02, depth: 0.45, width: 0.6, clearance: 0.311, distance: 0.293}
method: ellipsoid
