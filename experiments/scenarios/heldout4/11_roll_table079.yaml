# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 11_roll_table079
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/11_roll.obj, mass: 0.093, xy: [0.405, -0.13], yaw: 3.635, max_regions: 1}
environment: {kind: table, height: 0.793, distance: 0.285}
method: ellipsoid
