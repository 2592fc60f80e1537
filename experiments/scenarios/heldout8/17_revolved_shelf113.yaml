# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 17_revolved_shelf113
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/17_revolved.obj, mass: 0.173, xy: [0.481, -0.005], yaw: 4.01, max_regions: 3}
environment: {kind: fridge, shelf_height: 1.134, depth: 0.45, width: 0.6, clearance: 0.317, distance: 0.355}
method: ellipsoid
