# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 27_sphere_table070
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/27_sphere.obj, mass: 0.111, xy: [0.454, -0.175], yaw: 2.896, max_regions: 1}
environment: {kind: table, height: 0.701, distance: 0.284}
method: ellipsoid
