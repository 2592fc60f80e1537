# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 21_box_table056
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/21_box.obj, mass: 0.114, xy: [0.466, -0.152], yaw: 6.179, max_regions: 1}
environment: {kind: table, height: 0.561, distance: 0.331}
method: ellipsoid
