# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 19_revolved_table043
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/19_revolved.obj, mass: 0.75, xy: [0.49, -0.164], yaw: 1.718, max_regions: 3}
environment: {kind: table, height: 0.431, distance: 0.317}
method: ellipsoid
