# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 13_roll_shelf101
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/13_roll.obj, mass: 0.104, xy: [0.506, -0.178], yaw: 2.698, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.007, depth: 0.45, width: 0.6, clearance: 0.289, distance: 0.331}
method: ellipsoid
