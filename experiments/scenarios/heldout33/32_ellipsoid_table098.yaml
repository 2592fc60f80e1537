# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 32_ellipsoid_table098
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/32_ellipsoid.stl, mass: 0.201, xy: [0.523, 0.074], yaw: 0.129, max_regions: 1}
environment: {kind: table, height: 0.979, distance: 0.378}
method: ellipsoid
