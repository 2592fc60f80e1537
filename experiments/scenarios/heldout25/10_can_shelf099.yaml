# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 10_can_shelf099
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/10_can.obj, mass: 0.246, xy: [0.433, -0.113], yaw: 4.357, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.994, depth: 0.45, width: 0.6, clearance: 0.306, distance: 0.287}
method: ellipsoid
