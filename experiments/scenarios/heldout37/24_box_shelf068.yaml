# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 24_box_shelf068
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/24_box.stl, mass: 0.177, xy: [0.469, 0.107], yaw: 0.371, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.683, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.303}
method: ellipsoid
