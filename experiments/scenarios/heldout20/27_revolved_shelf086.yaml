# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 27_revolved_shelf086
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/27_revolved.stl, mass: 0.899, xy: [0.437, 0.09], yaw: 2.7, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.86, depth: 0.45, width: 0.6, clearance: 0.313, distance: 0.291}
method: ellipsoid
