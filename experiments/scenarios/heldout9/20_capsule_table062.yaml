# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 20_capsule_table062
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/20_capsule.obj, mass: 0.03, xy: [0.517, 0.068], yaw: 4.579, max_regions: 1}
environment: {kind: table, height: 0.619, distance: 0.375}
method: ellipsoid
