# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 12_roll_shelf101
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/12_roll.obj, mass: 0.314, xy: [0.492, -0.105], yaw: 1.014, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.008, depth: 0.45, width: 0.6, clearance: 0.289, distance: 0.353}
method: ellipsoid
