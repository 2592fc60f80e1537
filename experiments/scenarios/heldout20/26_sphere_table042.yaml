# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 26_sphere_table042
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/26_sphere.obj, mass: 0.077, xy: [0.44, -0.067], yaw: 6.032, max_regions: 1}
environment: {kind: table, height: 0.415, distance: 0.335}
method: ellipsoid
