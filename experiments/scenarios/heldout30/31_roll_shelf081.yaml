# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 31_roll_shelf081
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/31_roll.obj, mass: 0.562, xy: [0.473, -0.129], yaw: 1.262, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.814, depth: 0.45, width: 0.6, clearance: 0.303, distance: 0.314}
method: ellipsoid
