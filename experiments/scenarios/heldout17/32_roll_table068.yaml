# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 32_roll_table068
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/32_roll.obj, mass: 0.478, xy: [0.534, -0.016], yaw: 1.151, max_regions: 1}
environment: {kind: table, height: 0.681, distance: 0.3}
method: ellipsoid
