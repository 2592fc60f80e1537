# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 22_can_shelf053
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/22_can.stl, mass: 0.347, xy: [0.527, 0.053], yaw: 2.249, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.529, depth: 0.45, width: 0.6, clearance: 0.294, distance: 0.345}
method: ellipsoid
