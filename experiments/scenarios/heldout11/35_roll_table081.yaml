# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 35_roll_table081
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/35_roll.stl, mass: 0.29, xy: [0.479, -0.163], yaw: 2.378, max_regions: 1}
environment: {kind: table, height: 0.807, distance: 0.296}
method: ellipsoid
