# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 22_ellipsoid_shelf076
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/22_ellipsoid.stl, mass: 0.305, xy: [0.487, -0.039], yaw: 4.967, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.762, depth: 0.45, width: 0.6, clearance: 0.309, distance: 0.337}
method: ellipsoid
