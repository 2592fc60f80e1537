# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 04_sphere_table085
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/04_sphere.obj, mass: 0.172, xy: [0.497, 0.142], yaw: 0.453, max_regions: 1}
environment: {kind: table, height: 0.853, distance: 0.327}
method: ellipsoid
