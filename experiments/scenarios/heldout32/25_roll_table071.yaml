# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 25_roll_table071
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/25_roll.obj, mass: 0.676, xy: [0.537, -0.248], yaw: 2.852, max_regions: 1}
environment: {kind: table, height: 0.712, distance: 0.326}
method: ellipsoid
