# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 32_sphere_table074
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/32_sphere.obj, mass: 0.394, xy: [0.49, 0.069], yaw: 2.247, max_regions: 1}
environment: {kind: table, height: 0.741, distance: 0.295}
method: ellipsoid
