# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 00_can_shelf120
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/00_can.obj, mass: 0.136, xy: [0.534, -0.018], yaw: 2.339, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.197, depth: 0.45, width: 0.6, clearance: 0.3, distance: 0.291}
method: ellipsoid
