# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 32_box_table096
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/32_box.obj, mass: 0.291, xy: [0.44, 0.047], yaw: 3.81, max_regions: 1}
environment: {kind: table, height: 0.96, distance: 0.315}
method: ellipsoid
