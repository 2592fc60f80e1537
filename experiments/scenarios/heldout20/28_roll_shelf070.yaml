# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 28_roll_shelf070
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/28_roll.obj, mass: 0.401, xy: [0.484, -0.144], yaw: 3.613, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.698, depth: 0.45, width: 0.6, clearance: 0.303, distance: 0.3}
method: ellipsoid
