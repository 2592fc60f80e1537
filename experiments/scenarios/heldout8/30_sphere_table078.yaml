# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 30_sphere_table078
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/30_sphere.obj, mass: 0.11, xy: [0.54, -0.19], yaw: 0.278, max_regions: 1}
environment: {kind: table, height: 0.779, distance: 0.35}
method: ellipsoid
