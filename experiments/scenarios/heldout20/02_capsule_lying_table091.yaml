# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 02_capsule_lying_table091
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/02_capsule_lying.obj, mass: 0.05, xy: [0.499, 0.052], yaw: 3.614, max_regions: 1}
environment: {kind: table, height: 0.906, distance: 0.338}
method: ellipsoid
