# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 15_roll_table096
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/15_roll.obj, mass: 0.742, xy: [0.545, 0.149], yaw: 5.578, max_regions: 1}
environment: {kind: table, height: 0.956, distance: 0.284}
method: ellipsoid
