# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 20_roll_shelf098
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/20_roll.stl, mass: 0.117, xy: [0.487, 0.034], yaw: 4.943, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.978, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.331}
method: ellipsoid
