# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 29_capsule_lying_table089
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/29_capsule_lying.obj, mass: 0.384, xy: [0.419, 0.076], yaw: 2.464, max_regions: 1}
environment: {kind: table, height: 0.887, distance: 0.295}
method: ellipsoid
