# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 18_roll_table094
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/18_roll.obj, mass: 0.184, xy: [0.514, -0.104], yaw: 4.735, max_regions: 1}
environment: {kind: table, height: 0.936, distance: 0.312}
method: ellipsoid
