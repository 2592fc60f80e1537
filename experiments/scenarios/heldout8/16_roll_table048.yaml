# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 16_roll_table048
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/16_roll.stl, mass: 0.193, xy: [0.529, -0.075], yaw: 2.745, max_regions: 1}
environment: {kind: table, height: 0.475, distance: 0.365}
method: ellipsoid
