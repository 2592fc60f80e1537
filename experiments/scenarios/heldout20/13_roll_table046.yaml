# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 13_roll_table046
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/13_roll.obj, mass: 0.146, xy: [0.539, 0.091], yaw: 1.105, max_regions: 1}
environment: {kind: table, height: 0.457, distance: 0.338}
method: ellipsoid
