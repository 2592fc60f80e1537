# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 31_roll_shelf063
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/31_roll.stl, mass: 0.894, xy: [0.496, -0.096], yaw: 5.549, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.632, depth: 0.45, width: 0.6, clearance: 0.283, distance: 0.31}
method: ellipsoid
