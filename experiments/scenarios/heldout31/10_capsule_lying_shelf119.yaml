# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 10_capsule_lying_shelf119
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/10_capsule_lying.obj, mass: 0.127, xy: [0.53, -0.012], yaw: 3.41, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.188, depth: 0.45, width: 0.6, clearance: 0.29, distance: 0.358}
method: ellipsoid
