# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 22_roll_table083
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/22_roll.obj, mass: 0.517, xy: [0.532, -0.284], yaw: 5.413, max_regions: 1}
environment: {kind: table, height: 0.827, distance: 0.367}
method: ellipsoid
