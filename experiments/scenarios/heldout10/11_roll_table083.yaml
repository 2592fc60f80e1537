# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 11_roll_table083
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/11_roll.stl, mass: 0.598, xy: [0.491, 0.068], yaw: 4.757, max_regions: 1}
environment: {kind: table, height: 0.828, distance: 0.284}
method: ellipsoid
