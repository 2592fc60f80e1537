# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 12_ellipsoid_table084
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/12_ellipsoid.stl, mass: 0.087, xy: [0.439, -0.076], yaw: 3.669, max_regions: 1}
environment: {kind: table, height: 0.838, distance: 0.356}
method: ellipsoid
