# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 20_revolved_table066
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/20_revolved.obj, mass: 0.267, xy: [0.493, -0.047], yaw: 1.575, max_regions: 3}
environment: {kind: table, height: 0.657, distance: 0.362}
method: ellipsoid
