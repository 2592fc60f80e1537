# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 03_capsule_table086
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/03_capsule.obj, mass: 0.037, xy: [0.426, -0.1], yaw: 2.405, max_regions: 1}
environment: {kind: table, height: 0.864, distance: 0.309}
method: ellipsoid
