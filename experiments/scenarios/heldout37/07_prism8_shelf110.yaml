# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 07_prism8_shelf110
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/07_prism8.obj, mass: 0.427, xy: [0.449, -0.079], yaw: 0.684, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.097, depth: 0.45, width: 0.6, clearance: 0.281, distance: 0.303}
method: ellipsoid
