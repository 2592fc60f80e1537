# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 17_roll_table064
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/17_roll.stl, mass: 0.22, xy: [0.548, -0.225], yaw: 0.672, max_regions: 1}
environment: {kind: table, height: 0.635, distance: 0.314}
method: ellipsoid
