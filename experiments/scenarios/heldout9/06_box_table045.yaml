# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 06_box_table045
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/06_box.obj, mass: 0.188, xy: [0.525, -0.168], yaw: 5.09, max_regions: 1}
environment: {kind: table, height: 0.449, distance: 0.303}
method: ellipsoid
