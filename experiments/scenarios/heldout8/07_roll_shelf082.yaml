# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 07_roll_shelf082
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/07_roll.stl, mass: 0.095, xy: [0.539, 0.068], yaw: 1.49, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.819, depth: 0.45, width: 0.6, clearance: 0.287, distance: 0.339}
method: ellipsoid
