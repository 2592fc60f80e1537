# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 20_roll_table100
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/20_roll.obj, mass: 0.313, xy: [0.447, -0.132], yaw: 5.439, max_regions: 1}
environment: {kind: table, height: 1, distance: 0.323}
method: ellipsoid
