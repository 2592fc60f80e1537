# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 10_roll_shelf044
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/10_roll.stl, mass: 0.267, xy: [0.474, -0.048], yaw: 1.631, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.435, depth: 0.45, width: 0.6, clearance: 0.3, distance: 0.283}
method: ellipsoid
