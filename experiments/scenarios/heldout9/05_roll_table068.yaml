# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 05_roll_table068
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/05_roll.obj, mass: 0.134, xy: [0.541, -0.192], yaw: 4.03, max_regions: 1}
environment: {kind: table, height: 0.683, distance: 0.306}
method: ellipsoid
