# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 02_ellipsoid_table059
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/02_ellipsoid.stl, mass: 0.281, xy: [0.504, 0.075], yaw: 2.139, max_regions: 1}
environment: {kind: table, height: 0.588, distance: 0.285}
method: ellipsoid
