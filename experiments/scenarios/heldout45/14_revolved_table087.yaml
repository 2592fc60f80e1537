# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 14_revolved_table087
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/14_revolved.obj, mass: 0.147, xy: [0.523, -0.282], yaw: 3.385, max_regions: 3}
environment: {kind: table, height: 0.867, distance: 0.311}
method: ellipsoid
