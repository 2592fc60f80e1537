# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 34_roll_shelf080
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/34_roll.obj, mass: 0.397, xy: [0.529, -0.117], yaw: 6.108, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.804, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.34}
method: ellipsoid
