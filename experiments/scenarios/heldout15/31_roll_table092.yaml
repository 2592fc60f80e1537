# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 31_roll_table092
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/31_roll.obj, mass: 0.059, xy: [0.499, -0.279], yaw: 0.377, max_regions: 1}
environment: {kind: table, height: 0.923, distance: 0.377}
method: ellipsoid
