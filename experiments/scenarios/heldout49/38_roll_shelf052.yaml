# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 38_roll_shelf052
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/38_roll.obj, mass: 0.179, xy: [0.469, 0.116], yaw: 3.02, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.517, depth: 0.45, width: 0.6, clearance: 0.28, distance: 0.308}
method: ellipsoid
