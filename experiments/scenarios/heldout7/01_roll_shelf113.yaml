# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 01_roll_shelf113
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/01_roll.stl, mass: 0.077, xy: [0.454, -0.065], yaw: 1.316, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.126, depth: 0.45, width: 0.6, clearance: 0.314, distance: 0.314}
method: ellipsoid
