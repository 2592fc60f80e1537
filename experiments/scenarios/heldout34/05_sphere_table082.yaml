# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 05_sphere_table082
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/05_sphere.stl, mass: 0.08, xy: [0.511, 0.084], yaw: 5.806, max_regions: 1}
environment: {kind: table, height: 0.821, distance: 0.291}
method: ellipsoid
