# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 07_prism3_shelf043
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/07_prism3.obj, mass: 0.1, xy: [0.504, -0.178], yaw: 3.847, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.433, depth: 0.45, width: 0.6, clearance: 0.288, distance: 0.32}
method: ellipsoid
