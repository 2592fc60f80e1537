# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 36_prism8_shelf105
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/36_prism8.obj, mass: 0.221, xy: [0.434, -0.105], yaw: 4.588, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.053, depth: 0.45, width: 0.6, clearance: 0.3, distance: 0.334}
method: ellipsoid
