# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 00_roll_table063
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/00_roll.obj, mass: 0.517, xy: [0.417, 0.143], yaw: 3.638, max_regions: 1}
environment: {kind: table, height: 0.63, distance: 0.293}
method: ellipsoid
