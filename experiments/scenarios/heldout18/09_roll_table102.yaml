# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 09_roll_table102
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/09_roll.stl, mass: 0.108, xy: [0.438, -0.104], yaw: 5.738, max_regions: 1}
environment: {kind: table, height: 1.017, distance: 0.344}
method: ellipsoid
