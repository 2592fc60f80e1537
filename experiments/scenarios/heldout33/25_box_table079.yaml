# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 25_box_table079
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/25_box.obj, mass: 0.219, xy: [0.43, 0.105], yaw: 4.213, max_regions: 1}
environment: {kind: table, height: 0.793, distance: 0.321}
method: ellipsoid
