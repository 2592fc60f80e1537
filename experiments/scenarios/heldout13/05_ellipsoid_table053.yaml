# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 05_ellipsoid_table053
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/05_ellipsoid.stl, mass: 0.101, xy: [0.506, -0.089], yaw: 5.274, max_regions: 1}
environment: {kind: table, height: 0.529, distance: 0.322}
method: ellipsoid
