# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 21_prism3_shelf082
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/21_prism3.obj, mass: 0.195, xy: [0.523, 0.147], yaw: 0.881, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.82, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.355}
method: ellipsoid
