# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 04_roll_table086
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/04_roll.obj, mass: 0.108, xy: [0.497, 0.053], yaw: 3.45, max_regions: 1}
environment: {kind: table, height: 0.856, distance: 0.348}
method: ellipsoid
