# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 16_roll_table072
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/16_roll.obj, mass: 0.189, xy: [0.516, -0.038], yaw: 4.532, max_regions: 1}
environment: {kind: table, height: 0.72, distance: 0.342}
method: ellipsoid
