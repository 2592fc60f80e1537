# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 38_sphere_table057
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/38_sphere.obj, mass: 0.11, xy: [0.528, 0.064], yaw: 0.07, max_regions: 1}
environment: {kind: table, height: 0.573, distance: 0.291}
method: ellipsoid
