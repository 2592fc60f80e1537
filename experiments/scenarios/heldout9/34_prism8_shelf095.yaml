# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 34_prism8_shelf095
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/34_prism8.stl, mass: 0.383, xy: [0.435, 0.048], yaw: 1.123, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.954, depth: 0.45, width: 0.6, clearance: 0.301, distance: 0.331}
method: ellipsoid
