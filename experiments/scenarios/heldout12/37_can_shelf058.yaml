# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 37_can_shelf058
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/37_can.stl, mass: 0.778, xy: [0.506, -0.169], yaw: 4.707, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.585, depth: 0.45, width: 0.6, clearance: 0.297, distance: 0.363}
method: ellipsoid
