# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 07_can_table086
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/07_can.obj, mass: 0.113, xy: [0.511, -0.009], yaw: 0.843, max_regions: 1}
environment: {kind: table, height: 0.858, distance: 0.353}
method: ellipsoid
