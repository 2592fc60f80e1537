# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 37_box_table109
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/37_box.obj, mass: 0.265, xy: [0.433, -0.215], yaw: 2.696, max_regions: 1}
environment: {kind: table, height: 1.093, distance: 0.286}
method: ellipsoid
