# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 38_revolved_table083
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/38_revolved.obj, mass: 0.526, xy: [0.444, -0.242], yaw: 5.456, max_regions: 3}
environment: {kind: table, height: 0.826, distance: 0.285}
method: ellipsoid
