# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 36_box_table108
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/36_box.obj, mass: 0.379, xy: [0.51, -0.153], yaw: 2.902, max_regions: 1}
environment: {kind: table, height: 1.082, distance: 0.363}
method: ellipsoid
