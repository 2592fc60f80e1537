# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 19_box_table061
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/19_box.stl, mass: 0.109, xy: [0.431, 0.094], yaw: 0.19, max_regions: 1}
environment: {kind: table, height: 0.611, distance: 0.28}
method: ellipsoid
