# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 04_sphere_table063
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/04_sphere.stl, mass: 0.4, xy: [0.438, -0.141], yaw: 4.59, max_regions: 1}
environment: {kind: table, height: 0.626, distance: 0.346}
method: ellipsoid
