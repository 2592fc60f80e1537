# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 02_roll_table049
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/02_roll.stl, mass: 0.392, xy: [0.449, -0.034], yaw: 0.612, max_regions: 1}
environment: {kind: table, height: 0.493, distance: 0.303}
method: ellipsoid
