# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 27_prism3_shelf056
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/27_prism3.stl, mass: 0.068, xy: [0.505, -0.113], yaw: 5.552, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.558, depth: 0.45, width: 0.6, clearance: 0.292, distance: 0.282}
method: ellipsoid
