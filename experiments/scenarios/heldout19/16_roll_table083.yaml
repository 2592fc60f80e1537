# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 16_roll_table083
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/16_roll.obj, mass: 0.659, xy: [0.505, 0.093], yaw: 3.381, max_regions: 1}
environment: {kind: table, height: 0.826, distance: 0.355}
method: ellipsoid
