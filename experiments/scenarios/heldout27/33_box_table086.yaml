# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 33_box_table086
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/33_box.obj, mass: 0.184, xy: [0.535, 0.037], yaw: 2.269, max_regions: 1}
environment: {kind: table, height: 0.862, distance: 0.281}
method: ellipsoid
