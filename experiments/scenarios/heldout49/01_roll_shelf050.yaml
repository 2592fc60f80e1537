# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 01_roll_shelf050
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/01_roll.obj, mass: 0.297, xy: [0.483, 0.123], yaw: 4.401, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.5, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.292}
method: ellipsoid
