# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 10_box_shelf119
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/10_box.stl, mass: 0.654, xy: [0.533, 0.064], yaw: 5.585, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.194, depth: 0.45, width: 0.6, clearance: 0.298, distance: 0.377}
method: ellipsoid
