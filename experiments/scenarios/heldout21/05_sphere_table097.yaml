# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 05_sphere_table097
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/05_sphere.obj, mass: 0.181, xy: [0.525, -0.058], yaw: 1.375, max_regions: 1}
environment: {kind: table, height: 0.972, distance: 0.304}
method: ellipsoid
