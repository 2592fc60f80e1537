# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 34_roll_table101
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/34_roll.stl, mass: 0.382, xy: [0.517, -0.125], yaw: 2.712, max_regions: 1}
environment: {kind: table, height: 1.015, distance: 0.298}
method: ellipsoid
