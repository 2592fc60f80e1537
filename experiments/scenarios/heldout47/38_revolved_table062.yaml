# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 38_revolved_table062
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/38_revolved.obj, mass: 0.993, xy: [0.484, -0.241], yaw: 0.162, max_regions: 3}
environment: {kind: table, height: 0.623, distance: 0.297}
method: ellipsoid
