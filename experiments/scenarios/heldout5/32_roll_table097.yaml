# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 32_roll_table097
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/32_roll.obj, mass: 0.23, xy: [0.539, -0.258], yaw: 0.911, max_regions: 1}
environment: {kind: table, height: 0.973, distance: 0.377}
method: ellipsoid
