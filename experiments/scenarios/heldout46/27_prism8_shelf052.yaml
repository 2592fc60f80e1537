# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 27_prism8_shelf052
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/27_prism8.obj, mass: 0.159, xy: [0.46, 0.005], yaw: 3.979, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.517, depth: 0.45, width: 0.6, clearance: 0.291, distance: 0.368}
method: ellipsoid
