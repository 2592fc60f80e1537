# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 30_ellipsoid_shelf116
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/30_ellipsoid.obj, mass: 0.082, xy: [0.533, -0.137], yaw: 0.096, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.16, depth: 0.45, width: 0.6, clearance: 0.313, distance: 0.325}
method: ellipsoid
