# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 29_capsule_lying_table045
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/29_capsule_lying.stl, mass: 0.148, xy: [0.482, -0.05], yaw: 3.228, max_regions: 1}
environment: {kind: table, height: 0.452, distance: 0.306}
method: ellipsoid
