# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 26_roll_table101
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/26_roll.obj, mass: 0.063, xy: [0.497, 0.02], yaw: 3.354, max_regions: 1}
environment: {kind: table, height: 1.007, distance: 0.377}
method: ellipsoid
