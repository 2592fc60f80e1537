# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 23_sphere_table049
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/23_sphere.obj, mass: 0.206, xy: [0.491, -0.055], yaw: 0.907, max_regions: 1}
environment: {kind: table, height: 0.489, distance: 0.336}
method: ellipsoid
