# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 20_capsule_lying_table099
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/20_capsule_lying.obj, mass: 0.435, xy: [0.486, -0.075], yaw: 3.713, max_regions: 1}
environment: {kind: table, height: 0.994, distance: 0.299}
method: ellipsoid
