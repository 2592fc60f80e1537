# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 18_roll_table068
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/18_roll.obj, mass: 0.161, xy: [0.507, -0.187], yaw: 3.56, max_regions: 1}
environment: {kind: table, height: 0.676, distance: 0.354}
method: ellipsoid
