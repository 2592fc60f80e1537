# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 32_revolved_shelf078
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/32_revolved.stl, mass: 0.358, xy: [0.505, 0.108], yaw: 1.238, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.777, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.294}
method: ellipsoid
