# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 31_revolved_shelf044
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/31_revolved.stl, mass: 0.319, xy: [0.539, 0.067], yaw: 0.009, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.435, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.324}
method: ellipsoid
