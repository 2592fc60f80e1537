# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 24_roll_table064
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/24_roll.obj, mass: 0.558, xy: [0.465, -0.286], yaw: 5.763, max_regions: 1}
environment: {kind: table, height: 0.641, distance: 0.298}
method: ellipsoid
