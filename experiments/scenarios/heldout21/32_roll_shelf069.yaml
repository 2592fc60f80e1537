# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 32_roll_shelf069
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/32_roll.stl, mass: 0.11, xy: [0.403, 0.086], yaw: 3.894, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.688, depth: 0.45, width: 0.6, clearance: 0.293, distance: 0.296}
method: ellipsoid
