# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 38_can_shelf081
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/38_can.stl, mass: 0.359, xy: [0.438, 0.077], yaw: 2.816, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.807, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.354}
method: ellipsoid
