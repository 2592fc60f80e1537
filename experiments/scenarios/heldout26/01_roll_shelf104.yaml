# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 01_roll_shelf104
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/01_roll.obj, mass: 0.167, xy: [0.498, 0.015], yaw: 1.495, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.036, depth: 0.45, width: 0.6, clearance: 0.286, distance: 0.326}
method: ellipsoid
