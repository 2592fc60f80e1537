# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 05_revolved_shelf044
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/05_revolved.stl, mass: 0.408, xy: [0.469, -0.092], yaw: 2.326, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.438, depth: 0.45, width: 0.6, clearance: 0.317, distance: 0.354}
method: ellipsoid
