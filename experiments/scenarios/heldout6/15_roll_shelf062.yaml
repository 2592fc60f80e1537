# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 15_roll_shelf062
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/15_roll.obj, mass: 0.211, xy: [0.534, -0.156], yaw: 2.938, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.618, depth: 0.45, width: 0.6, clearance: 0.286, distance: 0.303}
method: ellipsoid
