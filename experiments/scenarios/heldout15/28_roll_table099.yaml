# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 28_roll_table099
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/28_roll.obj, mass: 0.186, xy: [0.434, 0.076], yaw: 4.539, max_regions: 1}
environment: {kind: table, height: 0.992, distance: 0.292}
method: ellipsoid
