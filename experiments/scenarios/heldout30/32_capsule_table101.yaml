# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 32_capsule_table101
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/32_capsule.obj, mass: 0.082, xy: [0.521, -0.262], yaw: 0.419, max_regions: 1}
environment: {kind: table, height: 1.014, distance: 0.329}
method: ellipsoid
