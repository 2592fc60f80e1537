# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 14_ellipsoid_table094
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/14_ellipsoid.stl, mass: 0.106, xy: [0.449, -0.298], yaw: 3.826, max_regions: 1}
environment: {kind: table, height: 0.937, distance: 0.328}
method: ellipsoid
