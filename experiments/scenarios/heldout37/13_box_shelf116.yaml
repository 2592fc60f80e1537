# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 13_box_shelf116
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/13_box.stl, mass: 0.224, xy: [0.518, -0.063], yaw: 2.567, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.159, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.348}
method: ellipsoid
