# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 33_roll_table101
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/33_roll.obj, mass: 0.182, xy: [0.503, -0.07], yaw: 5.711, max_regions: 1}
environment: {kind: table, height: 1.014, distance: 0.374}
method: ellipsoid
