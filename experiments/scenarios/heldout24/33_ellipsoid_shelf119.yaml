# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 33_ellipsoid_shelf119
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/33_ellipsoid.obj, mass: 0.136, xy: [0.488, 0.112], yaw: 1.047, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.19, depth: 0.45, width: 0.6, clearance: 0.289, distance: 0.281}
method: ellipsoid
