# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 36_roll_table093
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/36_roll.obj, mass: 0.341, xy: [0.463, -0.033], yaw: 0.476, max_regions: 1}
environment: {kind: table, height: 0.934, distance: 0.315}
method: ellipsoid
