# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 28_capsule_shelf116
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/28_capsule.obj, mass: 0.169, xy: [0.518, -0.055], yaw: 1.476, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.162, depth: 0.45, width: 0.6, clearance: 0.294, distance: 0.366}
method: ellipsoid
