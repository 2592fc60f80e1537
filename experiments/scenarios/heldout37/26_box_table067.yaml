# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 26_box_table067
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/26_box.obj, mass: 0.512, xy: [0.518, -0.298], yaw: 3.14, max_regions: 1}
environment: {kind: table, height: 0.666, distance: 0.359}
method: ellipsoid
