# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 17_box_shelf044
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/17_box.obj, mass: 0.496, xy: [0.536, 0.02], yaw: 0.739, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.445, depth: 0.45, width: 0.6, clearance: 0.293, distance: 0.291}
method: ellipsoid
