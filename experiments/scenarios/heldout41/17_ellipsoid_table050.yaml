# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 17_ellipsoid_table050
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/17_ellipsoid.stl, mass: 0.266, xy: [0.521, -0.23], yaw: 2.927, max_regions: 1}
environment: {kind: table, height: 0.505, distance: 0.297}
method: ellipsoid
