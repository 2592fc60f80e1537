# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 15_roll_table108
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/15_roll.obj, mass: 0.198, xy: [0.507, 0.131], yaw: 6.096, max_regions: 1}
environment: {kind: table, height: 1.083, distance: 0.377}
method: ellipsoid
