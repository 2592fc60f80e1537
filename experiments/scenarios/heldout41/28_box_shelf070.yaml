# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 28_box_shelf070
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/28_box.stl, mass: 0.2, xy: [0.511, 0.078], yaw: 5.659, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.696, depth: 0.45, width: 0.6, clearance: 0.299, distance: 0.298}
method: ellipsoid
