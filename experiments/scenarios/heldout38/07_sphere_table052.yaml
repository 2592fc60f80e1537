# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 07_sphere_table052
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/07_sphere.obj, mass: 0.081, xy: [0.47, -0.218], yaw: 4.035, max_regions: 1}
environment: {kind: table, height: 0.521, distance: 0.379}
method: ellipsoid
