# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 30_roll_table104
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/30_roll.stl, mass: 0.379, xy: [0.514, 0.093], yaw: 2.911, max_regions: 1}
environment: {kind: table, height: 1.042, distance: 0.303}
method: ellipsoid
