# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 14_box_shelf042
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/14_box.stl, mass: 0.13, xy: [0.401, -0.18], yaw: 2.974, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.425, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.291}
method: ellipsoid
