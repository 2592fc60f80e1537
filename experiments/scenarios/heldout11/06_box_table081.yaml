# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 06_box_table081
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/06_box.obj, mass: 0.675, xy: [0.505, -0.219], yaw: 6.21, max_regions: 1}
environment: {kind: table, height: 0.813, distance: 0.298}
method: ellipsoid
