# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 04_capsule_lying_table107
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/04_capsule_lying.obj, mass: 0.49, xy: [0.522, -0.12], yaw: 0.561, max_regions: 1}
environment: {kind: table, height: 1.066, distance: 0.362}
method: ellipsoid
