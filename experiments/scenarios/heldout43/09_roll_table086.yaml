# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 09_roll_table086
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/09_roll.stl, mass: 0.445, xy: [0.544, -0.114], yaw: 0.941, max_regions: 1}
environment: {kind: table, height: 0.865, distance: 0.334}
method: ellipsoid
