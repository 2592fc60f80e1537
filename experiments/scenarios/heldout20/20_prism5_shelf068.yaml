# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 20_prism5_shelf068
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/20_prism5.obj, mass: 0.234, xy: [0.41, 0.044], yaw: 3.679, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.677, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.315}
method: ellipsoid
