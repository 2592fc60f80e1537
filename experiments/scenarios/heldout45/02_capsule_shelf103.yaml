# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 02_capsule_shelf103
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/02_capsule.stl, mass: 0.167, xy: [0.455, -0.226], yaw: 4.478, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.034, depth: 0.45, width: 0.6, clearance: 0.309, distance: 0.288}
method: ellipsoid
