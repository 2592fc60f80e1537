# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 38_box_shelf094
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/38_box.obj, mass: 0.258, xy: [0.486, 0.07], yaw: 6.042, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.936, depth: 0.45, width: 0.6, clearance: 0.286, distance: 0.349}
method: ellipsoid
