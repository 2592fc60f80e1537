# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 19_prism7_shelf067
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/19_prism7.obj, mass: 0.084, xy: [0.507, -0.11], yaw: 0.237, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.673, depth: 0.45, width: 0.6, clearance: 0.302, distance: 0.328}
method: ellipsoid
