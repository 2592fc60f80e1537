# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 16_prism4_table074
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/16_prism4.obj, mass: 0.25, xy: [0.493, -0.114], yaw: 1.935, max_regions: 1}
environment: {kind: table, height: 0.744, distance: 0.37}
method: ellipsoid
