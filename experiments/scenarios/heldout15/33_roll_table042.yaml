# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 33_roll_table042
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/33_roll.obj, mass: 0.287, xy: [0.46, 0.006], yaw: 3.75, max_regions: 1}
environment: {kind: table, height: 0.424, distance: 0.316}
method: ellipsoid
