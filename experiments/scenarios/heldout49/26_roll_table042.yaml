# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 26_roll_table042
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/26_roll.obj, mass: 0.148, xy: [0.476, -0.094], yaw: 2.395, max_regions: 1}
environment: {kind: table, height: 0.424, distance: 0.336}
method: ellipsoid
