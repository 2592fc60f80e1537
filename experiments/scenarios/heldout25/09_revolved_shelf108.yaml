# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 09_revolved_shelf108
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/09_revolved.obj, mass: 0.483, xy: [0.543, -0.191], yaw: 3.061, max_regions: 3}
environment: {kind: fridge, shelf_height: 1.084, depth: 0.45, width: 0.6, clearance: 0.282, distance: 0.355}
method: ellipsoid
