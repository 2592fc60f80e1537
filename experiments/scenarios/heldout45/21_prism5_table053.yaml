# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 21_prism5_table053
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/21_prism5.obj, mass: 0.15, xy: [0.441, -0.115], yaw: 2.593, max_regions: 1}
environment: {kind: table, height: 0.527, distance: 0.284}
method: ellipsoid
