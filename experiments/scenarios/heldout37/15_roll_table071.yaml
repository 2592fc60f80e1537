# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 15_roll_table071
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/15_roll.stl, mass: 0.389, xy: [0.512, 0.013], yaw: 4.883, max_regions: 1}
environment: {kind: table, height: 0.707, distance: 0.292}
method: ellipsoid
