# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 14_sphere_table086
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/14_sphere.stl, mass: 0.315, xy: [0.539, -0.116], yaw: 4.594, max_regions: 1}
environment: {kind: table, height: 0.857, distance: 0.338}
method: ellipsoid
