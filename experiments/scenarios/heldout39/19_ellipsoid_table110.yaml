# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 19_ellipsoid_table110
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/19_ellipsoid.obj, mass: 0.181, xy: [0.499, -0.118], yaw: 4.495, max_regions: 1}
environment: {kind: table, height: 1.099, distance: 0.362}
method: ellipsoid
