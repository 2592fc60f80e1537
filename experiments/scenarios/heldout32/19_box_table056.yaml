# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 19_box_table056
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/19_box.obj, mass: 0.078, xy: [0.413, -0.142], yaw: 0.152, max_regions: 1}
environment: {kind: table, height: 0.561, distance: 0.282}
method: ellipsoid
