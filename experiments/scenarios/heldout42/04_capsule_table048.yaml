# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 04_capsule_table048
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/04_capsule.obj, mass: 0.332, xy: [0.504, -0.277], yaw: 6.133, max_regions: 1}
environment: {kind: table, height: 0.484, distance: 0.322}
method: ellipsoid
