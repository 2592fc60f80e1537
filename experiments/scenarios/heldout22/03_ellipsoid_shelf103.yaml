# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 03_ellipsoid_shelf103
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/03_ellipsoid.obj, mass: 0.052, xy: [0.531, -0.21], yaw: 2.487, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.03, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.281}
method: ellipsoid
