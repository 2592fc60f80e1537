# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 11_prism5_shelf093
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/11_prism5.obj, mass: 0.138, xy: [0.483, -0.177], yaw: 0.966, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.926, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.309}
method: ellipsoid
