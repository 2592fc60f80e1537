# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 29_roll_table045
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/29_roll.stl, mass: 0.304, xy: [0.515, -0.281], yaw: 4.884, max_regions: 1}
environment: {kind: table, height: 0.45, distance: 0.34}
method: ellipsoid
