# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 15_prism7_shelf098
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/15_prism7.stl, mass: 0.629, xy: [0.476, 0.014], yaw: 4.793, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.985, depth: 0.45, width: 0.6, clearance: 0.281, distance: 0.286}
method: ellipsoid
