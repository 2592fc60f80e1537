# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 12_revolved_table045
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/12_revolved.obj, mass: 0.403, xy: [0.509, 0.064], yaw: 5.706, max_regions: 3}
environment: {kind: table, height: 0.448, distance: 0.28}
method: ellipsoid
