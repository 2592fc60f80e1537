# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 08_roll_table108
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/08_roll.stl, mass: 0.059, xy: [0.428, -0.099], yaw: 0.386, max_regions: 1}
environment: {kind: table, height: 1.076, distance: 0.286}
method: ellipsoid
