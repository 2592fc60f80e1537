# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 29_revolved_table067
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/29_revolved.obj, mass: 0.259, xy: [0.463, -0.1], yaw: 2.805, max_regions: 3}
environment: {kind: table, height: 0.671, distance: 0.294}
method: ellipsoid
