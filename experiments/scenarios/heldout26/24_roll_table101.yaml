# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 24_roll_table101
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/24_roll.obj, mass: 0.048, xy: [0.482, -0.185], yaw: 5.789, max_regions: 1}
environment: {kind: table, height: 1.006, distance: 0.365}
method: ellipsoid
