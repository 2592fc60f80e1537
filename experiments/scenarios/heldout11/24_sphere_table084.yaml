# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 24_sphere_table084
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/24_sphere.obj, mass: 0.043, xy: [0.505, -0.034], yaw: 4.347, max_regions: 1}
environment: {kind: table, height: 0.842, distance: 0.311}
method: ellipsoid
