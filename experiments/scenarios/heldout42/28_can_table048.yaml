# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 28_can_table048
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/28_can.stl, mass: 0.071, xy: [0.474, 0.084], yaw: 5.926, max_regions: 1}
environment: {kind: table, height: 0.484, distance: 0.306}
method: ellipsoid
