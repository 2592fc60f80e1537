# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 02_capsule_table075
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/02_capsule.obj, mass: 0.144, xy: [0.435, -0.178], yaw: 3.247, max_regions: 1}
environment: {kind: table, height: 0.752, distance: 0.308}
method: ellipsoid
