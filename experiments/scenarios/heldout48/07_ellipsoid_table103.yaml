# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 07_ellipsoid_table103
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/07_ellipsoid.obj, mass: 0.107, xy: [0.432, -0.228], yaw: 4.823, max_regions: 1}
environment: {kind: table, height: 1.033, distance: 0.353}
method: ellipsoid
