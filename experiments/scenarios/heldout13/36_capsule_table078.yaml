# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 36_capsule_table078
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/36_capsule.obj, mass: 0.613, xy: [0.441, -0.204], yaw: 1.882, max_regions: 1}
environment: {kind: table, height: 0.785, distance: 0.297}
method: ellipsoid
