# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 00_can_shelf112
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/00_can.obj, mass: 0.52, xy: [0.537, 0.005], yaw: 4.781, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.12, depth: 0.45, width: 0.6, clearance: 0.301, distance: 0.376}
method: ellipsoid
