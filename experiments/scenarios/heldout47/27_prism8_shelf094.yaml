# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 27_prism8_shelf094
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/27_prism8.obj, mass: 0.38, xy: [0.427, -0.028], yaw: 3.91, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.936, depth: 0.45, width: 0.6, clearance: 0.314, distance: 0.299}
method: ellipsoid
