# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 24_sphere_table105
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/24_sphere.obj, mass: 0.073, xy: [0.504, -0.131], yaw: 2.413, max_regions: 1}
environment: {kind: table, height: 1.05, distance: 0.285}
method: ellipsoid
