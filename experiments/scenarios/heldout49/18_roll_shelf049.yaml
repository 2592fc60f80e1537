# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 18_roll_shelf049
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/18_roll.stl, mass: 0.329, xy: [0.508, 0.134], yaw: 4.543, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.493, depth: 0.45, width: 0.6, clearance: 0.288, distance: 0.343}
method: ellipsoid
