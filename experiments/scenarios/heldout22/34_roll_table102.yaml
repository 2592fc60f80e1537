# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 34_roll_table102
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/34_roll.stl, mass: 0.236, xy: [0.533, -0.161], yaw: 2.489, max_regions: 1}
environment: {kind: table, height: 1.017, distance: 0.315}
method: ellipsoid
