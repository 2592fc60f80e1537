# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 17_can_shelf058
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/17_can.stl, mass: 0.18, xy: [0.511, 0.026], yaw: 5.345, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.579, depth: 0.45, width: 0.6, clearance: 0.291, distance: 0.299}
method: ellipsoid
