# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 27_sphere_table079
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/27_sphere.obj, mass: 0.228, xy: [0.475, -0.121], yaw: 2.749, max_regions: 1}
environment: {kind: table, height: 0.793, distance: 0.289}
method: ellipsoid
