# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 21_roll_table070
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/21_roll.stl, mass: 0.159, xy: [0.541, 0.069], yaw: 1.488, max_regions: 1}
environment: {kind: table, height: 0.696, distance: 0.345}
method: ellipsoid
