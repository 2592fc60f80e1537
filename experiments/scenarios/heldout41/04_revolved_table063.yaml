# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 04_revolved_table063
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/04_revolved.stl, mass: 0.262, xy: [0.509, 0.085], yaw: 2.141, max_regions: 3}
environment: {kind: table, height: 0.632, distance: 0.284}
method: ellipsoid
