# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 18_roll_table061
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/18_roll.stl, mass: 0.197, xy: [0.46, 0.03], yaw: 2.449, max_regions: 1}
environment: {kind: table, height: 0.608, distance: 0.312}
method: ellipsoid
