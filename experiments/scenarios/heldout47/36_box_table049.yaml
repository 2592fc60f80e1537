# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 36_box_table049
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/36_box.stl, mass: 0.249, xy: [0.529, 0.034], yaw: 3.734, max_regions: 1}
environment: {kind: table, height: 0.491, distance: 0.331}
method: ellipsoid
