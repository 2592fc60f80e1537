# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 11_box_table109
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/11_box.stl, mass: 0.608, xy: [0.454, -0.195], yaw: 0.67, max_regions: 1}
environment: {kind: table, height: 1.092, distance: 0.331}
method: ellipsoid
