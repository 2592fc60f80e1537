# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 36_sphere_table099
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/36_sphere.stl, mass: 0.237, xy: [0.437, 0.119], yaw: 0.028, max_regions: 1}
environment: {kind: table, height: 0.992, distance: 0.293}
method: ellipsoid
