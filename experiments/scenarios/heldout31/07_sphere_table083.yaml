# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 07_sphere_table083
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/07_sphere.stl, mass: 0.069, xy: [0.459, -0.098], yaw: 3.196, max_regions: 1}
environment: {kind: table, height: 0.828, distance: 0.287}
method: ellipsoid
