# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 19_roll_table087
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/19_roll.obj, mass: 0.325, xy: [0.55, -0.092], yaw: 6.108, max_regions: 1}
environment: {kind: table, height: 0.868, distance: 0.292}
method: ellipsoid
