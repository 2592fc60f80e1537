# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 01_prism5_shelf040
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/01_prism5.stl, mass: 0.205, xy: [0.498, 0.003], yaw: 3.033, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.4, depth: 0.45, width: 0.6, clearance: 0.311, distance: 0.348}
method: ellipsoid
