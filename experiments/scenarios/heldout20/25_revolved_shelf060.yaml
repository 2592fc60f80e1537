# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 25_revolved_shelf060
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/25_revolved.stl, mass: 0.283, xy: [0.461, -0.141], yaw: 1.1, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.598, depth: 0.45, width: 0.6, clearance: 0.302, distance: 0.34}
method: ellipsoid
