# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 12_roll_table059
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/12_roll.obj, mass: 0.096, xy: [0.515, -0.141], yaw: 1.283, max_regions: 1}
environment: {kind: table, height: 0.586, distance: 0.338}
method: ellipsoid
