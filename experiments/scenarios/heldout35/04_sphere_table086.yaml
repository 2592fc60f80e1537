# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 04_sphere_table086
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/04_sphere.stl, mass: 0.285, xy: [0.409, -0.121], yaw: 2.553, max_regions: 1}
environment: {kind: table, height: 0.856, distance: 0.318}
method: ellipsoid
