# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 36_box_table100
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/36_box.obj, mass: 0.209, xy: [0.418, -0.152], yaw: 6.158, max_regions: 1}
environment: {kind: table, height: 1.001, distance: 0.29}
method: ellipsoid
