# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 39_revolved_table109
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/39_revolved.obj, mass: 0.689, xy: [0.513, -0.142], yaw: 0.356, max_regions: 3}
environment: {kind: table, height: 1.09, distance: 0.28}
method: ellipsoid
