# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 05_roll_table066
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/05_roll.obj, mass: 0.169, xy: [0.448, -0.059], yaw: 0.313, max_regions: 1}
environment: {kind: table, height: 0.662, distance: 0.316}
method: ellipsoid
