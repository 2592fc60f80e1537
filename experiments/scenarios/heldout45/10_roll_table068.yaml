# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 10_roll_table068
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/10_roll.obj, mass: 0.254, xy: [0.479, -0.177], yaw: 0.728, max_regions: 1}
environment: {kind: table, height: 0.681, distance: 0.339}
method: ellipsoid
