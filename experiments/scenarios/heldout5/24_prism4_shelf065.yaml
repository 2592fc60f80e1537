# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 24_prism4_shelf065
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/24_prism4.obj, mass: 0.33, xy: [0.527, 0.13], yaw: 0.6, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.653, depth: 0.45, width: 0.6, clearance: 0.293, distance: 0.295}
method: ellipsoid
