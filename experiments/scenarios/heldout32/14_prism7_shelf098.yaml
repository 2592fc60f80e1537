# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 14_prism7_shelf098
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/14_prism7.obj, mass: 0.035, xy: [0.52, -0.071], yaw: 1.648, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.975, depth: 0.45, width: 0.6, clearance: 0.29, distance: 0.349}
method: ellipsoid
