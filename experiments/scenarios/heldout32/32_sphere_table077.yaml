# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 32_sphere_table077
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/32_sphere.obj, mass: 0.039, xy: [0.522, 0.023], yaw: 5.813, max_regions: 1}
environment: {kind: table, height: 0.77, distance: 0.326}
method: ellipsoid
