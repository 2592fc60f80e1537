# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 20_prism8_shelf095
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/20_prism8.stl, mass: 0.265, xy: [0.505, -0.223], yaw: 2.622, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.949, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.28}
method: ellipsoid
