# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 33_sphere_table067
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/33_sphere.stl, mass: 0.326, xy: [0.546, 0.084], yaw: 3.4, max_regions: 1}
environment: {kind: table, height: 0.667, distance: 0.318}
method: ellipsoid
