# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 26_roll_shelf072
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/26_roll.obj, mass: 0.461, xy: [0.52, -0.101], yaw: 6.085, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.725, depth: 0.45, width: 0.6, clearance: 0.284, distance: 0.302}
method: ellipsoid
