# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 39_ellipsoid_shelf082
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/39_ellipsoid.stl, mass: 0.086, xy: [0.454, -0.059], yaw: 1.056, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.82, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.326}
method: ellipsoid
