# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 35_box_table049
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/35_box.stl, mass: 0.198, xy: [0.546, -0.079], yaw: 3.082, max_regions: 1}
environment: {kind: table, height: 0.487, distance: 0.3}
method: ellipsoid
