# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 09_can_shelf078
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/09_can.obj, mass: 0.606, xy: [0.481, -0.028], yaw: 3.808, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.785, depth: 0.45, width: 0.6, clearance: 0.301, distance: 0.308}
method: ellipsoid
