# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 35_can_shelf065
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/35_can.obj, mass: 0.418, xy: [0.411, 0.14], yaw: 5.037, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.65, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.297}
method: ellipsoid
