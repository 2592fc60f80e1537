# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 13_box_shelf104
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/13_box.stl, mass: 0.163, xy: [0.485, -0.074], yaw: 4.668, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.039, depth: 0.45, width: 0.6, clearance: 0.298, distance: 0.353}
method: ellipsoid
