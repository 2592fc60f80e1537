# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 35_revolved_shelf079
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/35_revolved.stl, mass: 0.196, xy: [0.463, -0.019], yaw: 1.905, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.789, depth: 0.45, width: 0.6, clearance: 0.312, distance: 0.319}
method: ellipsoid
