# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 06_revolved_table062
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/06_revolved.obj, mass: 0.379, xy: [0.528, -0.243], yaw: 2.514, max_regions: 3}
environment: {kind: table, height: 0.624, distance: 0.353}
method: ellipsoid
