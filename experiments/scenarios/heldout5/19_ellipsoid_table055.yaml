# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 19_ellipsoid_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/19_ellipsoid.stl, mass: 0.11, xy: [0.505, -0.149], yaw: 5.665, max_regions: 1}
environment: {kind: table, height: 0.546, distance: 0.325}
method: ellipsoid
