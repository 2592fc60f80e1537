# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 10_ellipsoid_table071
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/10_ellipsoid.stl, mass: 0.123, xy: [0.49, -0.022], yaw: 2.121, max_regions: 1}
environment: {kind: table, height: 0.707, distance: 0.335}
method: ellipsoid
