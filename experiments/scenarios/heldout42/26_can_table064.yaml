# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 26_can_table064
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/26_can.stl, mass: 0.227, xy: [0.425, -0.021], yaw: 0.525, max_regions: 1}
environment: {kind: table, height: 0.635, distance: 0.316}
method: ellipsoid
