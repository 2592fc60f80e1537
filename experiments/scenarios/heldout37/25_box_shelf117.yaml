# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 25_box_shelf117
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/25_box.obj, mass: 1.017, xy: [0.55, 0.027], yaw: 5.608, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.17, depth: 0.45, width: 0.6, clearance: 0.303, distance: 0.288}
method: ellipsoid
