# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 03_roll_shelf044
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/03_roll.stl, mass: 0.039, xy: [0.522, 0.042], yaw: 6.15, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.435, depth: 0.45, width: 0.6, clearance: 0.287, distance: 0.342}
method: ellipsoid
