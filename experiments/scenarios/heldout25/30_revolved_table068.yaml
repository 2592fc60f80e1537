# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 30_revolved_table068
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/30_revolved.obj, mass: 0.229, xy: [0.423, -0.155], yaw: 4.495, max_regions: 3}
environment: {kind: table, height: 0.676, distance: 0.307}
method: ellipsoid
