# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 31_roll_table058
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/31_roll.stl, mass: 0.105, xy: [0.436, 0.062], yaw: 3.742, max_regions: 1}
environment: {kind: table, height: 0.579, distance: 0.294}
method: ellipsoid
