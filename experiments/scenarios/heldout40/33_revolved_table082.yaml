# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 33_revolved_table082
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/33_revolved.stl, mass: 0.632, xy: [0.511, 0.021], yaw: 6.075, max_regions: 3}
environment: {kind: table, height: 0.825, distance: 0.354}
method: ellipsoid
