# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 25_can_shelf048
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/25_can.obj, mass: 0.062, xy: [0.512, 0.013], yaw: 4.801, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.485, depth: 0.45, width: 0.6, clearance: 0.307, distance: 0.3}
method: ellipsoid
