# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 06_revolved_shelf113
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/06_revolved.stl, mass: 0.46, xy: [0.507, -0.004], yaw: 0.487, max_regions: 3}
environment: {kind: fridge, shelf_height: 1.129, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.305}
method: ellipsoid
