# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 14_prism8_table049
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/14_prism8.stl, mass: 0.179, xy: [0.511, -0.123], yaw: 0.987, max_regions: 1}
environment: {kind: table, height: 0.494, distance: 0.336}
method: ellipsoid
