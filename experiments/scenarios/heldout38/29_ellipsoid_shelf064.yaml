# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 29_ellipsoid_shelf064
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/29_ellipsoid.stl, mass: 0.125, xy: [0.438, 0.13], yaw: 0.413, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.645, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.345}
method: ellipsoid
