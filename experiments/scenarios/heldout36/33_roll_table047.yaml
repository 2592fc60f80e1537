# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 33_roll_table047
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/33_roll.obj, mass: 0.101, xy: [0.468, -0.254], yaw: 6.229, max_regions: 1}
environment: {kind: table, height: 0.469, distance: 0.332}
method: ellipsoid
