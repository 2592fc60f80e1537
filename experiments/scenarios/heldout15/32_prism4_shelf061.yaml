# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 32_prism4_shelf061
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/32_prism4.obj, mass: 0.229, xy: [0.516, -0.041], yaw: 2.815, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.607, depth: 0.45, width: 0.6, clearance: 0.286, distance: 0.341}
method: ellipsoid
