# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 24_ellipsoid_shelf091
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/24_ellipsoid.obj, mass: 0.159, xy: [0.485, 0.118], yaw: 5.415, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.914, depth: 0.45, width: 0.6, clearance: 0.281, distance: 0.34}
method: ellipsoid
