# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 05_roll_table080
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/05_roll.stl, mass: 0.272, xy: [0.532, 0.005], yaw: 5.912, max_regions: 1}
environment: {kind: table, height: 0.798, distance: 0.298}
method: ellipsoid
