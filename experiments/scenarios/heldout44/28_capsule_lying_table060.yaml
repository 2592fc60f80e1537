# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 28_capsule_lying_table060
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/28_capsule_lying.obj, mass: 0.171, xy: [0.517, 0.139], yaw: 5.824, max_regions: 1}
environment: {kind: table, height: 0.602, distance: 0.305}
method: ellipsoid
