# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 31_sphere_table088
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/31_sphere.obj, mass: 0.087, xy: [0.511, -0.159], yaw: 4.107, max_regions: 1}
environment: {kind: table, height: 0.883, distance: 0.362}
method: ellipsoid
