# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 05_box_table085
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/05_box.stl, mass: 0.35, xy: [0.498, -0.204], yaw: 2.288, max_regions: 1}
environment: {kind: table, height: 0.85, distance: 0.323}
method: ellipsoid
