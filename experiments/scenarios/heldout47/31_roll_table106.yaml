# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 31_roll_table106
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/31_roll.obj, mass: 0.142, xy: [0.413, -0.167], yaw: 6.204, max_regions: 1}
environment: {kind: table, height: 1.062, distance: 0.323}
method: ellipsoid
