# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 10_roll_shelf083
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/10_roll.obj, mass: 0.372, xy: [0.547, -0.051], yaw: 0.079, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.827, depth: 0.45, width: 0.6, clearance: 0.294, distance: 0.372}
method: ellipsoid
