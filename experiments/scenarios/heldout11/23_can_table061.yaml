# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 23_can_table061
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/23_can.stl, mass: 0.364, xy: [0.456, 0.011], yaw: 2.403, max_regions: 1}
environment: {kind: table, height: 0.61, distance: 0.354}
method: ellipsoid
