# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 31_revolved_table103
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/31_revolved.obj, mass: 0.587, xy: [0.523, -0.19], yaw: 1.496, max_regions: 3}
environment: {kind: table, height: 1.028, distance: 0.356}
method: ellipsoid
