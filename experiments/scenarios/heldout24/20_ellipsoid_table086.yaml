# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 20_ellipsoid_table086
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/20_ellipsoid.obj, mass: 0.126, xy: [0.474, -0.161], yaw: 2.148, max_regions: 1}
environment: {kind: table, height: 0.864, distance: 0.33}
method: ellipsoid
