# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 11_box_shelf043
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/11_box.obj, mass: 0.047, xy: [0.423, -0.098], yaw: 4.566, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.427, depth: 0.45, width: 0.6, clearance: 0.289, distance: 0.304}
method: ellipsoid
