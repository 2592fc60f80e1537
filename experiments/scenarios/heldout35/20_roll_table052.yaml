# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 20_roll_table052
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/20_roll.obj, mass: 0.12, xy: [0.471, -0.177], yaw: 1.181, max_regions: 1}
environment: {kind: table, height: 0.521, distance: 0.322}
method: ellipsoid
