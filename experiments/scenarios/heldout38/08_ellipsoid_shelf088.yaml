# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 08_ellipsoid_shelf088
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/08_ellipsoid.stl, mass: 0.284, xy: [0.491, -0.088], yaw: 1.213, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.879, depth: 0.45, width: 0.6, clearance: 0.32, distance: 0.303}
method: ellipsoid
