# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 07_can_table041
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/07_can.stl, mass: 0.295, xy: [0.403, -0.22], yaw: 0.892, max_regions: 1}
environment: {kind: table, height: 0.413, distance: 0.294}
method: ellipsoid
