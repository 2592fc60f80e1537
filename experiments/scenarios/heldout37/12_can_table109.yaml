# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 12_can_table109
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/12_can.stl, mass: 0.759, xy: [0.523, -0.178], yaw: 3.755, max_regions: 1}
environment: {kind: table, height: 1.089, distance: 0.292}
method: ellipsoid
