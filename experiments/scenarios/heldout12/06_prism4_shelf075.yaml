# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 06_prism4_shelf075
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/06_prism4.obj, mass: 0.211, xy: [0.465, 0.01], yaw: 4.31, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.748, depth: 0.45, width: 0.6, clearance: 0.289, distance: 0.301}
method: ellipsoid
