# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 04_roll_table061
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/04_roll.obj, mass: 0.176, xy: [0.49, -0.057], yaw: 3.889, max_regions: 1}
environment: {kind: table, height: 0.612, distance: 0.284}
method: ellipsoid
