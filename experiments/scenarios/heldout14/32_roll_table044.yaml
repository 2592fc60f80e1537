# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 32_roll_table044
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/32_roll.stl, mass: 0.156, xy: [0.525, 0.025], yaw: 1.977, max_regions: 1}
environment: {kind: table, height: 0.443, distance: 0.325}
method: ellipsoid
