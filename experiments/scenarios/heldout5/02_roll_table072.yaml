# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 02_roll_table072
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/02_roll.obj, mass: 0.232, xy: [0.548, -0.082], yaw: 0.73, max_regions: 1}
environment: {kind: table, height: 0.724, distance: 0.334}
method: ellipsoid
