# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 02_prism5_shelf072
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/02_prism5.obj, mass: 0.037, xy: [0.403, -0.101], yaw: 3.124, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.72, depth: 0.45, width: 0.6, clearance: 0.306, distance: 0.337}
method: ellipsoid
