# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 00_box_table053
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/00_box.stl, mass: 0.358, xy: [0.527, 0.015], yaw: 1.537, max_regions: 1}
environment: {kind: table, height: 0.529, distance: 0.291}
method: ellipsoid
