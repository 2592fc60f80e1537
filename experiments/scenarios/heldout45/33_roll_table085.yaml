# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 33_roll_table085
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/33_roll.stl, mass: 0.303, xy: [0.516, -0.249], yaw: 1.664, max_regions: 1}
environment: {kind: table, height: 0.846, distance: 0.343}
method: ellipsoid
