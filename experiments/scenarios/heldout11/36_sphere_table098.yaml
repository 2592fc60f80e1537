# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 36_sphere_table098
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/36_sphere.obj, mass: 0.1, xy: [0.5, -0.181], yaw: 5.62, max_regions: 1}
environment: {kind: table, height: 0.981, distance: 0.371}
method: ellipsoid
