# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 10_roll_table082
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/10_roll.obj, mass: 0.561, xy: [0.473, -0.161], yaw: 2.371, max_regions: 1}
environment: {kind: table, height: 0.825, distance: 0.305}
method: ellipsoid
