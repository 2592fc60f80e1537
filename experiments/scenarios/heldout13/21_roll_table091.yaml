# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 21_roll_table091
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/21_roll.stl, mass: 0.234, xy: [0.47, -0.123], yaw: 5.483, max_regions: 1}
environment: {kind: table, height: 0.908, distance: 0.294}
method: ellipsoid
