# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 38_roll_shelf090
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/38_roll.obj, mass: 0.227, xy: [0.523, 0.09], yaw: 5.925, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.902, depth: 0.45, width: 0.6, clearance: 0.28, distance: 0.306}
method: ellipsoid
