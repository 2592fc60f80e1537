# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 30_box_shelf118
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/30_box.stl, mass: 0.554, xy: [0.445, -0.041], yaw: 4.084, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.182, depth: 0.45, width: 0.6, clearance: 0.294, distance: 0.335}
method: ellipsoid
