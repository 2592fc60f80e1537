# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 03_revolved_table106
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/03_revolved.obj, mass: 0.097, xy: [0.444, 0.015], yaw: 3.213, max_regions: 3}
environment: {kind: table, height: 1.062, distance: 0.31}
method: ellipsoid
