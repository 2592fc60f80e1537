# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 12_prism5_shelf051
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/12_prism5.stl, mass: 0.097, xy: [0.454, -0.228], yaw: 5.681, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.508, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.355}
method: ellipsoid
