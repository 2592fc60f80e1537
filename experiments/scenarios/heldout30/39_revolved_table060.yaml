# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 39_revolved_table060
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/39_revolved.obj, mass: 0.268, xy: [0.529, -0.22], yaw: 5.248, max_regions: 3}
environment: {kind: table, height: 0.601, distance: 0.287}
method: ellipsoid
