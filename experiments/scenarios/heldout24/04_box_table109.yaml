# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 04_box_table109
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/04_box.stl, mass: 0.201, xy: [0.517, 0.074], yaw: 0.22, max_regions: 1}
environment: {kind: table, height: 1.087, distance: 0.346}
method: ellipsoid
