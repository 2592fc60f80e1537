# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 06_can_table048
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/06_can.obj, mass: 0.239, xy: [0.459, -0.219], yaw: 5.632, max_regions: 1}
environment: {kind: table, height: 0.481, distance: 0.306}
method: ellipsoid
