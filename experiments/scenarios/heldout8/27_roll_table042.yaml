# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 27_roll_table042
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/27_roll.stl, mass: 0.598, xy: [0.502, -0.247], yaw: 0.299, max_regions: 1}
environment: {kind: table, height: 0.419, distance: 0.312}
method: ellipsoid
