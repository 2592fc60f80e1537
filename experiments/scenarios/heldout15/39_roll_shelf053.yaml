# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 39_roll_shelf053
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/39_roll.obj, mass: 0.167, xy: [0.462, -0.038], yaw: 5.236, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.531, depth: 0.45, width: 0.6, clearance: 0.289, distance: 0.332}
method: ellipsoid
