# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 05_capsule_shelf112
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/05_capsule.stl, mass: 0.482, xy: [0.52, -0.012], yaw: 5.766, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.118, depth: 0.45, width: 0.6, clearance: 0.286, distance: 0.317}
method: ellipsoid
