# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 34_roll_table084
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/34_roll.stl, mass: 0.325, xy: [0.55, -0.001], yaw: 0.161, max_regions: 1}
environment: {kind: table, height: 0.839, distance: 0.336}
method: ellipsoid
