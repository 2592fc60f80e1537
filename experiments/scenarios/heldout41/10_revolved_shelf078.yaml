# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 10_revolved_shelf078
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/10_revolved.stl, mass: 0.262, xy: [0.438, -0.178], yaw: 2.118, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.777, depth: 0.45, width: 0.6, clearance: 0.286, distance: 0.315}
method: ellipsoid
