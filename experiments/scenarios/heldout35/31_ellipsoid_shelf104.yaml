# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 31_ellipsoid_shelf104
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/31_ellipsoid.obj, mass: 0.305, xy: [0.478, -0], yaw: 0.086, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.045, depth: 0.45, width: 0.6, clearance: 0.317, distance: 0.294}
method: ellipsoid
