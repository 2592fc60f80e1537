# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 24_ellipsoid_shelf056
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/24_ellipsoid.obj, mass: 0.317, xy: [0.438, -0.194], yaw: 1.49, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.564, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.283}
method: ellipsoid
