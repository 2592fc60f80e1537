# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 34_sphere_table044
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/34_sphere.obj, mass: 0.067, xy: [0.541, -0.29], yaw: 1.403, max_regions: 1}
environment: {kind: table, height: 0.442, distance: 0.318}
method: ellipsoid
