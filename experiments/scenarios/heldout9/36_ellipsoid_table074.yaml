# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 36_ellipsoid_table074
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/36_ellipsoid.stl, mass: 0.258, xy: [0.417, -0.193], yaw: 5.575, max_regions: 1}
environment: {kind: table, height: 0.744, distance: 0.316}
method: ellipsoid
