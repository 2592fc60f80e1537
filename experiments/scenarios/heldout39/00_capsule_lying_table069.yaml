# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 00_capsule_lying_table069
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/00_capsule_lying.obj, mass: 0.064, xy: [0.543, 0.101], yaw: 1.751, max_regions: 1}
environment: {kind: table, height: 0.694, distance: 0.325}
method: ellipsoid
