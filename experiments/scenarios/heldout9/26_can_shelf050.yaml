# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 26_can_shelf050
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/26_can.stl, mass: 0.054, xy: [0.494, 0.085], yaw: 3.411, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.503, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.28}
method: ellipsoid
