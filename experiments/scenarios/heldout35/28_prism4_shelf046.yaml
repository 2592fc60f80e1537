# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 28_prism4_shelf046
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/28_prism4.stl, mass: 0.398, xy: [0.53, 0.001], yaw: 0.856, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.459, depth: 0.45, width: 0.6, clearance: 0.32, distance: 0.363}
method: ellipsoid
