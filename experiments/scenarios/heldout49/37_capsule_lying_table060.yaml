# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 37_capsule_lying_table060
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/37_capsule_lying.obj, mass: 0.282, xy: [0.459, -0.187], yaw: 2.096, max_regions: 1}
environment: {kind: table, height: 0.599, distance: 0.313}
method: ellipsoid
