# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 18_revolved_table040
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/18_revolved.obj, mass: 0.225, xy: [0.506, -0.051], yaw: 3.037, max_regions: 3}
environment: {kind: table, height: 0.405, distance: 0.321}
method: ellipsoid
