# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 36_capsule_table042
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/36_capsule.obj, mass: 0.337, xy: [0.441, -0.043], yaw: 0.972, max_regions: 1}
environment: {kind: table, height: 0.42, distance: 0.308}
method: ellipsoid
