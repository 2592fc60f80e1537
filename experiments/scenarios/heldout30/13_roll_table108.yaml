# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 13_roll_table108
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/13_roll.stl, mass: 0.213, xy: [0.503, 0.146], yaw: 3.799, max_regions: 1}
environment: {kind: table, height: 1.077, distance: 0.332}
method: ellipsoid
