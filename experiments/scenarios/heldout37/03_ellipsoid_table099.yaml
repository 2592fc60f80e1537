# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 03_ellipsoid_table099
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/03_ellipsoid.obj, mass: 0.208, xy: [0.445, -0.074], yaw: 5.694, max_regions: 1}
environment: {kind: table, height: 0.986, distance: 0.356}
method: ellipsoid
