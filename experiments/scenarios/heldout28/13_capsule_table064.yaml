# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 13_capsule_table064
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/13_capsule.obj, mass: 0.089, xy: [0.521, -0.281], yaw: 0.707, max_regions: 1}
environment: {kind: table, height: 0.636, distance: 0.309}
method: ellipsoid
