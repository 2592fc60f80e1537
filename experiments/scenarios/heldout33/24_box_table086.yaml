# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 24_box_table086
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/24_box.obj, mass: 0.232, xy: [0.409, -0.244], yaw: 2.943, max_regions: 1}
environment: {kind: table, height: 0.864, distance: 0.293}
method: ellipsoid
