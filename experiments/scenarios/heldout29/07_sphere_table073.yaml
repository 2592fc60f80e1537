# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 07_sphere_table073
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/07_sphere.stl, mass: 0.217, xy: [0.429, -0.004], yaw: 1.36, max_regions: 1}
environment: {kind: table, height: 0.729, distance: 0.281}
method: ellipsoid
