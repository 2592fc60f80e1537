# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 21_box_shelf096
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/21_box.stl, mass: 0.193, xy: [0.456, -0.056], yaw: 5.108, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.963, depth: 0.45, width: 0.6, clearance: 0.307, distance: 0.314}
method: ellipsoid
