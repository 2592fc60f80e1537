# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 09_revolved_shelf094
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/09_revolved.stl, mass: 0.276, xy: [0.496, 0.017], yaw: 1.335, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.943, depth: 0.45, width: 0.6, clearance: 0.301, distance: 0.317}
method: ellipsoid
