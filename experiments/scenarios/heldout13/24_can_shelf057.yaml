# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 24_can_shelf057
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/24_can.obj, mass: 0.407, xy: [0.522, 0.134], yaw: 0.38, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.572, depth: 0.45, width: 0.6, clearance: 0.29, distance: 0.347}
method: ellipsoid
