# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 28_capsule_lying_table098
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/28_capsule_lying.obj, mass: 0.14, xy: [0.516, 0.046], yaw: 1.876, max_regions: 1}
environment: {kind: table, height: 0.98, distance: 0.281}
method: ellipsoid
