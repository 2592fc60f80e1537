# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 31_capsule_shelf092
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/31_capsule.obj, mass: 0.403, xy: [0.41, 0.005], yaw: 1.753, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.92, depth: 0.45, width: 0.6, clearance: 0.3, distance: 0.337}
method: ellipsoid
