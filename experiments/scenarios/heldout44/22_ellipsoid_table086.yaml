# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 22_ellipsoid_table086
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/22_ellipsoid.obj, mass: 0.043, xy: [0.409, -0.11], yaw: 0.362, max_regions: 1}
environment: {kind: table, height: 0.86, distance: 0.282}
method: ellipsoid
