# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 39_roll_table077
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/39_roll.obj, mass: 0.192, xy: [0.493, -0.252], yaw: 1.653, max_regions: 1}
environment: {kind: table, height: 0.771, distance: 0.297}
method: ellipsoid
