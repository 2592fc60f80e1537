# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 31_sphere_table061
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/31_sphere.obj, mass: 0.16, xy: [0.443, -0.105], yaw: 0.722, max_regions: 1}
environment: {kind: table, height: 0.606, distance: 0.308}
method: ellipsoid
