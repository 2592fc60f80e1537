# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 20_sphere_table093
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/20_sphere.obj, mass: 0.041, xy: [0.512, -0.155], yaw: 4.404, max_regions: 1}
environment: {kind: table, height: 0.93, distance: 0.325}
method: ellipsoid
