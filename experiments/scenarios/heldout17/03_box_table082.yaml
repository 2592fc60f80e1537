# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 03_box_table082
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/03_box.stl, mass: 0.402, xy: [0.547, -0.011], yaw: 6.182, max_regions: 1}
environment: {kind: table, height: 0.825, distance: 0.367}
method: ellipsoid
