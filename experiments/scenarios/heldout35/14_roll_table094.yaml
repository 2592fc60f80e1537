# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 14_roll_table094
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/14_roll.obj, mass: 0.494, xy: [0.524, 0.036], yaw: 3.798, max_regions: 1}
environment: {kind: table, height: 0.937, distance: 0.364}
method: ellipsoid
