# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 04_ellipsoid_table090
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/04_ellipsoid.stl, mass: 0.093, xy: [0.511, -0.023], yaw: 2.678, max_regions: 1}
environment: {kind: table, height: 0.902, distance: 0.362}
method: ellipsoid
