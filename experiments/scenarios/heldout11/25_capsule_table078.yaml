# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 25_capsule_table078
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/25_capsule.obj, mass: 0.232, xy: [0.437, 0.127], yaw: 4.824, max_regions: 1}
environment: {kind: table, height: 0.781, distance: 0.371}
method: ellipsoid
