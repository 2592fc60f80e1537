# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 33_box_shelf089
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/33_box.stl, mass: 0.251, xy: [0.425, 0.061], yaw: 5.286, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.893, depth: 0.45, width: 0.6, clearance: 0.298, distance: 0.299}
method: ellipsoid
