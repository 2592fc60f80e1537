# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 06_capsule_table109
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/06_capsule.obj, mass: 0.364, xy: [0.422, 0.055], yaw: 3.004, max_regions: 1}
environment: {kind: table, height: 1.094, distance: 0.341}
method: ellipsoid
