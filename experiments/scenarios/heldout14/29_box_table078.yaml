# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 29_box_table078
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/29_box.obj, mass: 0.158, xy: [0.452, -0.219], yaw: 5.103, max_regions: 1}
environment: {kind: table, height: 0.777, distance: 0.346}
method: ellipsoid
