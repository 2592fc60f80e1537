# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 17_box_table080
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/17_box.obj, mass: 1.025, xy: [0.453, 0.133], yaw: 3.239, max_regions: 1}
environment: {kind: table, height: 0.795, distance: 0.296}
method: ellipsoid
