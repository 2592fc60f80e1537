# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 05_ellipsoid_table071
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/05_ellipsoid.obj, mass: 0.213, xy: [0.51, -0.088], yaw: 5.773, max_regions: 1}
environment: {kind: table, height: 0.709, distance: 0.336}
method: ellipsoid
