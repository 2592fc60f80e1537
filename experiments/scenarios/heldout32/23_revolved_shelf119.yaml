# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 23_revolved_shelf119
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/23_revolved.stl, mass: 0.14, xy: [0.416, -0.027], yaw: 0.301, max_regions: 3}
environment: {kind: fridge, shelf_height: 1.19, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.332}
method: ellipsoid
