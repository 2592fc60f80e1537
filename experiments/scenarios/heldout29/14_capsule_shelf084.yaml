# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 14_capsule_shelf084
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/14_capsule.stl, mass: 0.435, xy: [0.469, 0.067], yaw: 1.534, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.843, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.293}
method: ellipsoid
