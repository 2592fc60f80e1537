# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 07_roll_table089
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/07_roll.stl, mass: 0.415, xy: [0.473, -0.104], yaw: 0.746, max_regions: 1}
environment: {kind: table, height: 0.89, distance: 0.305}
method: ellipsoid
