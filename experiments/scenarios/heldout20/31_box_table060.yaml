# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 31_box_table060
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/31_box.obj, mass: 0.246, xy: [0.459, -0.038], yaw: 5.168, max_regions: 1}
environment: {kind: table, height: 0.598, distance: 0.366}
method: ellipsoid
