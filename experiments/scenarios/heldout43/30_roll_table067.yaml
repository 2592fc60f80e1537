# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 30_roll_table067
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/30_roll.obj, mass: 0.372, xy: [0.449, -0.264], yaw: 2.437, max_regions: 1}
environment: {kind: table, height: 0.673, distance: 0.297}
method: ellipsoid
