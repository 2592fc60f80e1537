# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 23_roll_shelf076
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/23_roll.obj, mass: 0.464, xy: [0.484, -0.028], yaw: 4.118, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.757, depth: 0.45, width: 0.6, clearance: 0.301, distance: 0.359}
method: ellipsoid
