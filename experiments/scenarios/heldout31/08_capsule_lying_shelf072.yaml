# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 08_capsule_lying_shelf072
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/08_capsule_lying.obj, mass: 0.275, xy: [0.496, -0.048], yaw: 5.646, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.725, depth: 0.45, width: 0.6, clearance: 0.293, distance: 0.302}
method: ellipsoid
