# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 25_box_table044
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/25_box.obj, mass: 0.516, xy: [0.503, 0.034], yaw: 0.934, max_regions: 1}
environment: {kind: table, height: 0.443, distance: 0.315}
method: ellipsoid
