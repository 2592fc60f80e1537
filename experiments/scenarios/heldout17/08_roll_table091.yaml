# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 08_roll_table091
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/08_roll.stl, mass: 0.443, xy: [0.495, 0.142], yaw: 3.11, max_regions: 1}
environment: {kind: table, height: 0.91, distance: 0.3}
method: ellipsoid
