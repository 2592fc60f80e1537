# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 21_box_table097
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/21_box.obj, mass: 0.258, xy: [0.474, -0.24], yaw: 5.137, max_regions: 1}
environment: {kind: table, height: 0.972, distance: 0.366}
method: ellipsoid
