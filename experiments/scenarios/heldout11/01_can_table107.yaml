# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 01_can_table107
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/01_can.stl, mass: 0.276, xy: [0.512, -0.007], yaw: 4.42, max_regions: 1}
environment: {kind: table, height: 1.069, distance: 0.363}
method: ellipsoid
