# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 29_roll_table088
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/29_roll.stl, mass: 0.328, xy: [0.546, -0.296], yaw: 5.701, max_regions: 1}
environment: {kind: table, height: 0.878, distance: 0.351}
method: ellipsoid
