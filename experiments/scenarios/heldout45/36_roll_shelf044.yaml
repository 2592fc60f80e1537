# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 36_roll_shelf044
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/36_roll.obj, mass: 0.185, xy: [0.431, -0.12], yaw: 0.697, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.439, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.281}
method: ellipsoid
