# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 02_capsule_table086
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/02_capsule.obj, mass: 0.139, xy: [0.434, -0.086], yaw: 1.813, max_regions: 1}
environment: {kind: table, height: 0.859, distance: 0.365}
method: ellipsoid
