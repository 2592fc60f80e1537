# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 18_prism5_shelf104
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/18_prism5.stl, mass: 0.142, xy: [0.415, 0.047], yaw: 4.897, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.043, depth: 0.45, width: 0.6, clearance: 0.287, distance: 0.324}
method: ellipsoid
