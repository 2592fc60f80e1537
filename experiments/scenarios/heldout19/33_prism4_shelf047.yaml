# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 33_prism4_shelf047
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/33_prism4.obj, mass: 0.52, xy: [0.433, 0.013], yaw: 4.999, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.474, depth: 0.45, width: 0.6, clearance: 0.299, distance: 0.336}
method: ellipsoid
