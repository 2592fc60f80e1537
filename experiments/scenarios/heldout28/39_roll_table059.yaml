# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 39_roll_table059
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/39_roll.stl, mass: 0.216, xy: [0.535, -0.267], yaw: 3.148, max_regions: 1}
environment: {kind: table, height: 0.586, distance: 0.318}
method: ellipsoid
