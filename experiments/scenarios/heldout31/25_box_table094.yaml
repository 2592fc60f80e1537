# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 25_box_table094
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/25_box.stl, mass: 0.281, xy: [0.402, -0.207], yaw: 3.021, max_regions: 1}
environment: {kind: table, height: 0.936, distance: 0.293}
method: ellipsoid
