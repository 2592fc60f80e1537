# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 32_sphere_table066
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/32_sphere.stl, mass: 0.191, xy: [0.42, -0.052], yaw: 6.033, max_regions: 1}
environment: {kind: table, height: 0.658, distance: 0.296}
method: ellipsoid
