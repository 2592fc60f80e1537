# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 24_roll_shelf100
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/24_roll.obj, mass: 0.278, xy: [0.453, 0.135], yaw: 3.284, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.002, depth: 0.45, width: 0.6, clearance: 0.282, distance: 0.328}
method: ellipsoid
