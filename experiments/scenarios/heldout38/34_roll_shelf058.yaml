# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 34_roll_shelf058
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/34_roll.stl, mass: 0.088, xy: [0.52, -0.006], yaw: 0.913, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.577, depth: 0.45, width: 0.6, clearance: 0.316, distance: 0.346}
method: ellipsoid
