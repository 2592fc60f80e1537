# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 01_capsule_lying_shelf100
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/01_capsule_lying.obj, mass: 0.177, xy: [0.468, -0.142], yaw: 1.598, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.005, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.305}
method: ellipsoid
