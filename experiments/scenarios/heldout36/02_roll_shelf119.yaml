# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 02_roll_shelf119
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/02_roll.stl, mass: 0.546, xy: [0.438, 0.019], yaw: 3.303, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.189, depth: 0.45, width: 0.6, clearance: 0.29, distance: 0.293}
method: ellipsoid
