# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 10_revolved_shelf088
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/10_revolved.stl, mass: 0.169, xy: [0.448, -0.056], yaw: 6.049, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.88, depth: 0.45, width: 0.6, clearance: 0.284, distance: 0.31}
method: ellipsoid
