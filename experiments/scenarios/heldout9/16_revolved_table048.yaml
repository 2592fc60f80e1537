# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 16_revolved_table048
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/16_revolved.stl, mass: 0.587, xy: [0.497, 0.14], yaw: 6.128, max_regions: 3}
environment: {kind: table, height: 0.478, distance: 0.305}
method: ellipsoid
