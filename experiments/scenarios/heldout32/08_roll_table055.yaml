# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 08_roll_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/08_roll.obj, mass: 0.245, xy: [0.455, -0.165], yaw: 1.238, max_regions: 1}
environment: {kind: table, height: 0.554, distance: 0.285}
method: ellipsoid
