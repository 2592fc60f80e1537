# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 12_sphere_table090
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/12_sphere.stl, mass: 0.485, xy: [0.494, -0.179], yaw: 2.07, max_regions: 1}
environment: {kind: table, height: 0.9, distance: 0.33}
method: ellipsoid
