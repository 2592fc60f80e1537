# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 23_prism7_table045
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/23_prism7.obj, mass: 0.032, xy: [0.522, -0.249], yaw: 0.217, max_regions: 1}
environment: {kind: table, height: 0.452, distance: 0.309}
method: ellipsoid
