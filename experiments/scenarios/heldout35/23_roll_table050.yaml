# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 23_roll_table050
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/23_roll.stl, mass: 0.335, xy: [0.51, -0.277], yaw: 4.013, max_regions: 1}
environment: {kind: table, height: 0.499, distance: 0.354}
method: ellipsoid
