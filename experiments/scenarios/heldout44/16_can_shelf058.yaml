# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 16_can_shelf058
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/16_can.obj, mass: 0.235, xy: [0.458, -0.139], yaw: 5.432, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.585, depth: 0.45, width: 0.6, clearance: 0.293, distance: 0.368}
method: ellipsoid
