# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 33_roll_table049
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/33_roll.stl, mass: 0.261, xy: [0.544, -0.231], yaw: 4.399, max_regions: 1}
environment: {kind: table, height: 0.488, distance: 0.357}
method: ellipsoid
