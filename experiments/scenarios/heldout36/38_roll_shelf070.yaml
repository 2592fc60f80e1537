# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 38_roll_shelf070
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/38_roll.obj, mass: 0.315, xy: [0.508, 0.088], yaw: 5.02, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.7, depth: 0.45, width: 0.6, clearance: 0.311, distance: 0.284}
method: ellipsoid
