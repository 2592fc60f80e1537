# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 17_prism6_shelf067
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/17_prism6.stl, mass: 0.531, xy: [0.536, -0.201], yaw: 4.944, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.669, depth: 0.45, width: 0.6, clearance: 0.311, distance: 0.355}
method: ellipsoid
