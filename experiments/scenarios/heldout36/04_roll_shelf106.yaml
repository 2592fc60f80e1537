# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 04_roll_shelf106
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/04_roll.stl, mass: 0.443, xy: [0.538, -0.131], yaw: 2.363, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.061, depth: 0.45, width: 0.6, clearance: 0.307, distance: 0.354}
method: ellipsoid
