# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 34_sphere_table043
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/34_sphere.obj, mass: 0.39, xy: [0.496, 0.112], yaw: 4.111, max_regions: 1}
environment: {kind: table, height: 0.43, distance: 0.304}
method: ellipsoid
