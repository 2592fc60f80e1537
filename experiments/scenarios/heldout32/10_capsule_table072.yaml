# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 10_capsule_table072
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/10_capsule.obj, mass: 0.103, xy: [0.493, 0.042], yaw: 1.808, max_regions: 1}
environment: {kind: table, height: 0.719, distance: 0.378}
method: ellipsoid
