# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 38_prism4_shelf095
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/38_prism4.stl, mass: 0.075, xy: [0.43, -0.015], yaw: 0.211, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.948, depth: 0.45, width: 0.6, clearance: 0.307, distance: 0.302}
method: ellipsoid
