# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 20_ellipsoid_table072
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/20_ellipsoid.obj, mass: 0.114, xy: [0.535, 0.053], yaw: 5.157, max_regions: 1}
environment: {kind: table, height: 0.715, distance: 0.364}
method: ellipsoid
