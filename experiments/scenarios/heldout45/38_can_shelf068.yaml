# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 38_can_shelf068
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/38_can.stl, mass: 0.36, xy: [0.545, -0.11], yaw: 3.347, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.685, depth: 0.45, width: 0.6, clearance: 0.311, distance: 0.346}
method: ellipsoid
