# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 09_roll_shelf116
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/09_roll.stl, mass: 0.345, xy: [0.513, -0.124], yaw: 4.997, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.157, depth: 0.45, width: 0.6, clearance: 0.303, distance: 0.316}
method: ellipsoid
