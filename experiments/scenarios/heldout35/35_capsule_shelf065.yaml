# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 35_capsule_shelf065
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/35_capsule.obj, mass: 0.176, xy: [0.497, 0.1], yaw: 1.993, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.65, depth: 0.45, width: 0.6, clearance: 0.287, distance: 0.377}
method: ellipsoid
