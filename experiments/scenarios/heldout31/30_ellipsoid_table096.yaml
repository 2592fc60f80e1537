# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 30_ellipsoid_table096
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/30_ellipsoid.obj, mass: 0.152, xy: [0.542, -0.151], yaw: 3.284, max_regions: 1}
environment: {kind: table, height: 0.962, distance: 0.336}
method: ellipsoid
