# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 15_roll_table096
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/15_roll.obj, mass: 0.06, xy: [0.521, -0.012], yaw: 1.045, max_regions: 1}
environment: {kind: table, height: 0.958, distance: 0.29}
method: ellipsoid
