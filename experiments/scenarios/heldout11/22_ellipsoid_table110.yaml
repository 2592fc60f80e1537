# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 22_ellipsoid_table110
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/22_ellipsoid.obj, mass: 0.176, xy: [0.457, -0.18], yaw: 1.343, max_regions: 1}
environment: {kind: table, height: 1.095, distance: 0.292}
method: ellipsoid
