# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 01_can_shelf085
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/01_can.obj, mass: 0.17, xy: [0.478, -0.12], yaw: 1.917, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.854, depth: 0.45, width: 0.6, clearance: 0.297, distance: 0.361}
method: ellipsoid
