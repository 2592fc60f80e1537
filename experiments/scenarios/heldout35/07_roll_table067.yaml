# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 07_roll_table067
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/07_roll.stl, mass: 0.218, xy: [0.452, -0.118], yaw: 1.106, max_regions: 1}
environment: {kind: table, height: 0.67, distance: 0.299}
method: ellipsoid
