# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 34_roll_shelf095
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/34_roll.obj, mass: 0.392, xy: [0.527, -0.141], yaw: 2.608, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.95, depth: 0.45, width: 0.6, clearance: 0.294, distance: 0.287}
method: ellipsoid
