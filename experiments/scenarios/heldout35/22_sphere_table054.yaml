# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 22_sphere_table054
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/22_sphere.stl, mass: 0.197, xy: [0.492, 0.042], yaw: 2.793, max_regions: 1}
environment: {kind: table, height: 0.537, distance: 0.284}
method: ellipsoid
