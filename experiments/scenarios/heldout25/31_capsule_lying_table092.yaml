# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 31_capsule_lying_table092
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/31_capsule_lying.obj, mass: 0.063, xy: [0.493, 0.15], yaw: 1.699, max_regions: 1}
environment: {kind: table, height: 0.925, distance: 0.33}
method: ellipsoid
