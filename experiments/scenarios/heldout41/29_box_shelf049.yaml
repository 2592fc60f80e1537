# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 29_box_shelf049
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/29_box.obj, mass: 0.06, xy: [0.492, 0.092], yaw: 6.21, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.49, depth: 0.45, width: 0.6, clearance: 0.289, distance: 0.331}
method: ellipsoid
