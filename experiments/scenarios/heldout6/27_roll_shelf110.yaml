# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 27_roll_shelf110
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/27_roll.stl, mass: 0.165, xy: [0.462, -0.011], yaw: 2.887, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.101, depth: 0.45, width: 0.6, clearance: 0.291, distance: 0.305}
method: ellipsoid
