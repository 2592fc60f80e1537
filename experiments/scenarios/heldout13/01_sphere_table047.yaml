# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 01_sphere_table047
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/01_sphere.stl, mass: 0.092, xy: [0.508, 0.094], yaw: 4.884, max_regions: 1}
environment: {kind: table, height: 0.469, distance: 0.34}
method: ellipsoid
