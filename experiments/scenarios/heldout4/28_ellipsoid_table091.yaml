# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 28_ellipsoid_table091
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/28_ellipsoid.stl, mass: 0.192, xy: [0.459, 0.113], yaw: 6.054, max_regions: 1}
environment: {kind: table, height: 0.912, distance: 0.377}
method: ellipsoid
