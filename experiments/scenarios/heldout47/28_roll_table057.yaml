# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 28_roll_table057
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/28_roll.stl, mass: 0.206, xy: [0.531, 0.03], yaw: 4.695, max_regions: 1}
environment: {kind: table, height: 0.567, distance: 0.345}
method: ellipsoid
