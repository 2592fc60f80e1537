# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 34_ellipsoid_table057
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/34_ellipsoid.obj, mass: 0.063, xy: [0.424, -0.061], yaw: 3.47, max_regions: 1}
environment: {kind: table, height: 0.572, distance: 0.323}
method: ellipsoid
