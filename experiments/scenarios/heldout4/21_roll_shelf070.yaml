# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 21_roll_shelf070
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/21_roll.obj, mass: 0.496, xy: [0.45, -0.164], yaw: 1.077, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.699, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.313}
method: ellipsoid
