# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 39_ellipsoid_table108
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/39_ellipsoid.obj, mass: 0.125, xy: [0.408, -0.299], yaw: 5.741, max_regions: 1}
environment: {kind: table, height: 1.085, distance: 0.302}
method: ellipsoid
