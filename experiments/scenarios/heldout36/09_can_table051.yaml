# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 09_can_table051
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/09_can.stl, mass: 0.592, xy: [0.515, 0.014], yaw: 0.334, max_regions: 1}
environment: {kind: table, height: 0.506, distance: 0.301}
method: ellipsoid
