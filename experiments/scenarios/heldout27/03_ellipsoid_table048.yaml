# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 03_ellipsoid_table048
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/03_ellipsoid.obj, mass: 0.051, xy: [0.536, 0.072], yaw: 2.825, max_regions: 1}
environment: {kind: table, height: 0.479, distance: 0.379}
method: ellipsoid
