# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 00_roll_shelf090
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/00_roll.obj, mass: 0.367, xy: [0.535, 0.017], yaw: 0.504, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.904, depth: 0.45, width: 0.6, clearance: 0.287, distance: 0.358}
method: ellipsoid
