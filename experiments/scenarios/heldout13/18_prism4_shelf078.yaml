# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 18_prism4_shelf078
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/18_prism4.stl, mass: 0.173, xy: [0.518, 0.004], yaw: 3.423, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.785, depth: 0.45, width: 0.6, clearance: 0.309, distance: 0.303}
method: ellipsoid
