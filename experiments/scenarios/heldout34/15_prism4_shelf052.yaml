# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 15_prism4_shelf052
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/15_prism4.obj, mass: 0.194, xy: [0.456, 0.147], yaw: 4.854, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.523, depth: 0.45, width: 0.6, clearance: 0.313, distance: 0.343}
method: ellipsoid
