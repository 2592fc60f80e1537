# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 07_capsule_lying_table062
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/07_capsule_lying.obj, mass: 0.044, xy: [0.507, -0.029], yaw: 1.44, max_regions: 1}
environment: {kind: table, height: 0.619, distance: 0.352}
method: ellipsoid
