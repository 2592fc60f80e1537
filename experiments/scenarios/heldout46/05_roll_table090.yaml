# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 05_roll_table090
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/05_roll.obj, mass: 0.11, xy: [0.55, -0.118], yaw: 3.47, max_regions: 1}
environment: {kind: table, height: 0.901, distance: 0.367}
method: ellipsoid
