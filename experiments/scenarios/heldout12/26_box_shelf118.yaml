# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 26_box_shelf118
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/26_box.stl, mass: 0.15, xy: [0.501, 0.05], yaw: 1.682, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.183, depth: 0.45, width: 0.6, clearance: 0.292, distance: 0.327}
method: ellipsoid
