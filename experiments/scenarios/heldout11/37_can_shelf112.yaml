# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 37_can_shelf112
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/37_can.stl, mass: 0.067, xy: [0.43, 0.069], yaw: 3.485, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.123, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.305}
method: ellipsoid
