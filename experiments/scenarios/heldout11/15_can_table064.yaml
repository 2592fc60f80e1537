# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 15_can_table064
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/15_can.stl, mass: 0.527, xy: [0.543, 0.035], yaw: 6.205, max_regions: 1}
environment: {kind: table, height: 0.645, distance: 0.295}
method: ellipsoid
