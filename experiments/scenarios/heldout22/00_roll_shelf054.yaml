# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 00_roll_shelf054
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/00_roll.obj, mass: 0.095, xy: [0.476, -0.146], yaw: 6.047, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.535, depth: 0.45, width: 0.6, clearance: 0.302, distance: 0.298}
method: ellipsoid
