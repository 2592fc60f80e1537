# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 05_roll_table041
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/05_roll.obj, mass: 0.24, xy: [0.493, -0.072], yaw: 4.326, max_regions: 1}
environment: {kind: table, height: 0.408, distance: 0.345}
method: ellipsoid
