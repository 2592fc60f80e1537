# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 29_roll_table088
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/29_roll.obj, mass: 0.225, xy: [0.492, 0.143], yaw: 1.188, max_regions: 1}
environment: {kind: table, height: 0.876, distance: 0.311}
method: ellipsoid
