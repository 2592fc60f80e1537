# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 34_roll_shelf072
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/34_roll.stl, mass: 0.351, xy: [0.429, -0.113], yaw: 5.444, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.716, depth: 0.45, width: 0.6, clearance: 0.302, distance: 0.287}
method: ellipsoid
