# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 03_can_shelf064
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/03_can.obj, mass: 0.189, xy: [0.444, -0.217], yaw: 2.742, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.64, depth: 0.45, width: 0.6, clearance: 0.286, distance: 0.359}
method: ellipsoid
