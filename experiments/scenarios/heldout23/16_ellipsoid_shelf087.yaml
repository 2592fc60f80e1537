# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 16_ellipsoid_shelf087
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/16_ellipsoid.obj, mass: 0.185, xy: [0.498, 0.089], yaw: 0.834, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.868, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.282}
method: ellipsoid
