# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 26_roll_shelf071
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/26_roll.obj, mass: 0.405, xy: [0.5, -0.028], yaw: 0.058, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.713, depth: 0.45, width: 0.6, clearance: 0.287, distance: 0.323}
method: ellipsoid
