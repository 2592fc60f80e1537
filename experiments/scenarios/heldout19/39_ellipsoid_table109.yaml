# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 39_ellipsoid_table109
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/39_ellipsoid.obj, mass: 0.277, xy: [0.451, -0.174], yaw: 2.081, max_regions: 1}
environment: {kind: table, height: 1.088, distance: 0.355}
method: ellipsoid
