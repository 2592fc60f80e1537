# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 16_ellipsoid_shelf047
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/16_ellipsoid.obj, mass: 0.068, xy: [0.454, -0.126], yaw: 5.089, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.473, depth: 0.45, width: 0.6, clearance: 0.314, distance: 0.298}
method: ellipsoid
