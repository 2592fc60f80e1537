# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 37_sphere_table080
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/37_sphere.stl, mass: 0.156, xy: [0.442, -0.252], yaw: 0.112, max_regions: 1}
environment: {kind: table, height: 0.795, distance: 0.311}
method: ellipsoid
