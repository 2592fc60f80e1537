# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 35_roll_table042
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/35_roll.stl, mass: 0.216, xy: [0.483, -0.191], yaw: 4.959, max_regions: 1}
environment: {kind: table, height: 0.424, distance: 0.309}
method: ellipsoid
