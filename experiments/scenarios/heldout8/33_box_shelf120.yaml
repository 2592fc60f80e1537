# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 33_box_shelf120
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/33_box.obj, mass: 0.181, xy: [0.52, -0.163], yaw: 5.682, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.2, depth: 0.45, width: 0.6, clearance: 0.304, distance: 0.338}
method: ellipsoid
