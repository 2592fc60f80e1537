# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 06_ellipsoid_shelf088
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/06_ellipsoid.obj, mass: 0.255, xy: [0.482, -0.012], yaw: 5.877, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.88, depth: 0.45, width: 0.6, clearance: 0.302, distance: 0.314}
method: ellipsoid
