# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 03_ellipsoid_table093
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/03_ellipsoid.obj, mass: 0.178, xy: [0.426, -0.218], yaw: 3.893, max_regions: 1}
environment: {kind: table, height: 0.928, distance: 0.322}
method: ellipsoid
