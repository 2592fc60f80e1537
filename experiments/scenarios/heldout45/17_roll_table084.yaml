# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 17_roll_table084
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/17_roll.stl, mass: 0.062, xy: [0.51, -0.035], yaw: 3.713, max_regions: 1}
environment: {kind: table, height: 0.843, distance: 0.31}
method: ellipsoid
