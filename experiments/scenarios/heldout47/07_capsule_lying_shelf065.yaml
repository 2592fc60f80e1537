# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 07_capsule_lying_shelf065
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/07_capsule_lying.obj, mass: 0.347, xy: [0.483, -0.105], yaw: 5.849, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.65, depth: 0.45, width: 0.6, clearance: 0.3, distance: 0.308}
method: ellipsoid
