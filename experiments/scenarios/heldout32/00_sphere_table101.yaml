# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 00_sphere_table101
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/00_sphere.stl, mass: 0.335, xy: [0.421, -0.152], yaw: 2.567, max_regions: 1}
environment: {kind: table, height: 1.013, distance: 0.305}
method: ellipsoid
