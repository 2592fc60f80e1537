# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 07_roll_shelf093
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/07_roll.stl, mass: 0.074, xy: [0.498, -0.176], yaw: 1.39, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.926, depth: 0.45, width: 0.6, clearance: 0.307, distance: 0.335}
method: ellipsoid
