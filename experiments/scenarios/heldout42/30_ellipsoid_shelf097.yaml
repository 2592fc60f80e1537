# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 30_ellipsoid_shelf097
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/30_ellipsoid.obj, mass: 0.222, xy: [0.494, -0.036], yaw: 1.588, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.967, depth: 0.45, width: 0.6, clearance: 0.294, distance: 0.34}
method: ellipsoid
