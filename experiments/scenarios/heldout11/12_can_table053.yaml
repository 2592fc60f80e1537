# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 12_can_table053
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/12_can.stl, mass: 0.617, xy: [0.47, -0.207], yaw: 2.293, max_regions: 1}
environment: {kind: table, height: 0.529, distance: 0.313}
method: ellipsoid
