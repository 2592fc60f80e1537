# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 09_ellipsoid_table073
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/09_ellipsoid.stl, mass: 0.382, xy: [0.427, 0.037], yaw: 1.67, max_regions: 1}
environment: {kind: table, height: 0.733, distance: 0.314}
method: ellipsoid
