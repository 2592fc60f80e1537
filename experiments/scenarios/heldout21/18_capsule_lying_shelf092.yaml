# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 18_capsule_lying_shelf092
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/18_capsule_lying.obj, mass: 0.312, xy: [0.501, 0.041], yaw: 4.658, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.917, depth: 0.45, width: 0.6, clearance: 0.299, distance: 0.342}
method: ellipsoid
