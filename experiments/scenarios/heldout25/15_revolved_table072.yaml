# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 15_revolved_table072
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/15_revolved.obj, mass: 0.323, xy: [0.547, -0.188], yaw: 1.938, max_regions: 3}
environment: {kind: table, height: 0.718, distance: 0.354}
method: ellipsoid
