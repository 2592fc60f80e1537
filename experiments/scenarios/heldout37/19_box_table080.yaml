# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 19_box_table080
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/19_box.stl, mass: 0.27, xy: [0.486, -0.19], yaw: 3.929, max_regions: 1}
environment: {kind: table, height: 0.796, distance: 0.352}
method: ellipsoid
