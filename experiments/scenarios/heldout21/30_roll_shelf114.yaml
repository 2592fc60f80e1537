# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 30_roll_shelf114
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/30_roll.obj, mass: 0.183, xy: [0.535, 0.088], yaw: 1.386, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.14, depth: 0.45, width: 0.6, clearance: 0.293, distance: 0.35}
method: ellipsoid
