# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 37_roll_shelf086
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/37_roll.obj, mass: 0.165, xy: [0.506, -0.103], yaw: 5.629, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.857, depth: 0.45, width: 0.6, clearance: 0.309, distance: 0.301}
method: ellipsoid
