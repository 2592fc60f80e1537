# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 12_ellipsoid_table080
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/12_ellipsoid.obj, mass: 0.216, xy: [0.499, -0.049], yaw: 5.693, max_regions: 1}
environment: {kind: table, height: 0.796, distance: 0.38}
method: ellipsoid
