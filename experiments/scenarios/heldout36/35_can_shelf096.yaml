# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 35_can_shelf096
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/35_can.obj, mass: 0.249, xy: [0.416, -0.092], yaw: 4.527, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.957, depth: 0.45, width: 0.6, clearance: 0.314, distance: 0.295}
method: ellipsoid
