# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 18_capsule_shelf052
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/18_capsule.obj, mass: 0.149, xy: [0.521, -0.093], yaw: 3.66, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.516, depth: 0.45, width: 0.6, clearance: 0.318, distance: 0.369}
method: ellipsoid
