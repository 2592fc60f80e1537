# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 35_box_table070
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/35_box.obj, mass: 0.167, xy: [0.518, -0.299], yaw: 3.163, max_regions: 1}
environment: {kind: table, height: 0.701, distance: 0.32}
method: ellipsoid
