# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 30_ellipsoid_table101
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/30_ellipsoid.obj, mass: 0.134, xy: [0.446, -0.088], yaw: 3.792, max_regions: 1}
environment: {kind: table, height: 1.009, distance: 0.303}
method: ellipsoid
