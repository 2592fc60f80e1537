# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 00_capsule_table108
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/00_capsule.obj, mass: 0.043, xy: [0.489, 0.143], yaw: 4.43, max_regions: 1}
environment: {kind: table, height: 1.085, distance: 0.31}
method: ellipsoid
