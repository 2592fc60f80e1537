# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 23_roll_shelf089
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/23_roll.stl, mass: 0.158, xy: [0.483, -0.118], yaw: 2.414, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.889, depth: 0.45, width: 0.6, clearance: 0.312, distance: 0.338}
method: ellipsoid
