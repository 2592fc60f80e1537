# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 24_capsule_lying_table102
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/24_capsule_lying.stl, mass: 0.079, xy: [0.434, -0.145], yaw: 5.769, max_regions: 1}
environment: {kind: table, height: 1.022, distance: 0.323}
method: ellipsoid
