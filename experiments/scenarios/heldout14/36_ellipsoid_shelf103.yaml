# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 36_ellipsoid_shelf103
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/36_ellipsoid.obj, mass: 0.15, xy: [0.53, 0.105], yaw: 2.271, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.032, depth: 0.45, width: 0.6, clearance: 0.316, distance: 0.287}
method: ellipsoid
