# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 07_sphere_table091
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/07_sphere.obj, mass: 0.309, xy: [0.511, 0.041], yaw: 5.747, max_regions: 1}
environment: {kind: table, height: 0.909, distance: 0.337}
method: ellipsoid
