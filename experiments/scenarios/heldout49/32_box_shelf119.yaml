# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 32_box_shelf119
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/32_box.obj, mass: 0.391, xy: [0.496, -0.053], yaw: 1.68, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.187, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.305}
method: ellipsoid
