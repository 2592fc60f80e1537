# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 01_can_table072
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/01_can.obj, mass: 0.185, xy: [0.527, -0.265], yaw: 0.763, max_regions: 1}
environment: {kind: table, height: 0.717, distance: 0.325}
method: ellipsoid
