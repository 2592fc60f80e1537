# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 08_roll_table041
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/08_roll.stl, mass: 0.741, xy: [0.496, -0.296], yaw: 2.44, max_regions: 1}
environment: {kind: table, height: 0.413, distance: 0.358}
method: ellipsoid
