# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 13_prism7_shelf093
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/13_prism7.stl, mass: 0.128, xy: [0.49, -0.054], yaw: 5.707, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.928, depth: 0.45, width: 0.6, clearance: 0.284, distance: 0.353}
method: ellipsoid
