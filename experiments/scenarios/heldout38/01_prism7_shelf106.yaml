# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 01_prism7_shelf106
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/01_prism7.obj, mass: 0.162, xy: [0.431, -0.072], yaw: 5.173, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.062, depth: 0.45, width: 0.6, clearance: 0.297, distance: 0.355}
method: ellipsoid
