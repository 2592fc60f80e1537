# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 03_roll_table084
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/03_roll.obj, mass: 0.348, xy: [0.541, -0.015], yaw: 0.865, max_regions: 1}
environment: {kind: table, height: 0.835, distance: 0.314}
method: ellipsoid
