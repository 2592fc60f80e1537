# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 11_box_table053
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/11_box.obj, mass: 0.999, xy: [0.416, -0.168], yaw: 6.04, max_regions: 1}
environment: {kind: table, height: 0.529, distance: 0.291}
method: ellipsoid
