# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 14_revolved_table064
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/14_revolved.stl, mass: 0.269, xy: [0.502, -0.249], yaw: 0.134, max_regions: 3}
environment: {kind: table, height: 0.64, distance: 0.337}
method: ellipsoid
