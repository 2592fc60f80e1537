# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 08_roll_table102
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/08_roll.stl, mass: 0.223, xy: [0.546, -0.249], yaw: 1.824, max_regions: 1}
environment: {kind: table, height: 1.018, distance: 0.286}
method: ellipsoid
