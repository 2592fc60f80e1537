# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 23_box_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/23_box.stl, mass: 0.433, xy: [0.54, 0.034], yaw: 2.807, max_regions: 1}
environment: {kind: table, height: 0.546, distance: 0.284}
method: ellipsoid
