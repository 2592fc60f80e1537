# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 02_revolved_table108
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/02_revolved.obj, mass: 0.39, xy: [0.513, -0.153], yaw: 3.977, max_regions: 3}
environment: {kind: table, height: 1.079, distance: 0.294}
method: ellipsoid
