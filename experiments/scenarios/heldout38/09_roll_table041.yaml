# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 09_roll_table041
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/09_roll.stl, mass: 0.525, xy: [0.439, -0.084], yaw: 4.648, max_regions: 1}
environment: {kind: table, height: 0.409, distance: 0.308}
method: ellipsoid
