# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 10_box_table101
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/10_box.obj, mass: 0.122, xy: [0.446, -0.266], yaw: 6.141, max_regions: 1}
environment: {kind: table, height: 1.011, distance: 0.311}
method: ellipsoid
