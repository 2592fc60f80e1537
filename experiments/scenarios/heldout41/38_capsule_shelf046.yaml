# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 38_capsule_shelf046
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/38_capsule.obj, mass: 0.089, xy: [0.46, -0.018], yaw: 0.364, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.464, depth: 0.45, width: 0.6, clearance: 0.282, distance: 0.296}
method: ellipsoid
