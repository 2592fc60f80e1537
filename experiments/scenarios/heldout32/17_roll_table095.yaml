# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 17_roll_table095
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/17_roll.obj, mass: 0.235, xy: [0.539, -0.291], yaw: 4.589, max_regions: 1}
environment: {kind: table, height: 0.947, distance: 0.329}
method: ellipsoid
