# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 18_ellipsoid_table098
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/18_ellipsoid.obj, mass: 0.274, xy: [0.51, 0.065], yaw: 1.369, max_regions: 1}
environment: {kind: table, height: 0.985, distance: 0.363}
method: ellipsoid
