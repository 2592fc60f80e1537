# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 34_ellipsoid_shelf079
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/34_ellipsoid.obj, mass: 0.116, xy: [0.471, -0.136], yaw: 5.515, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.794, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.371}
method: ellipsoid
