# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 03_capsule_shelf088
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/03_capsule.stl, mass: 0.241, xy: [0.444, 0.113], yaw: 4.637, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.884, depth: 0.45, width: 0.6, clearance: 0.313, distance: 0.3}
method: ellipsoid
