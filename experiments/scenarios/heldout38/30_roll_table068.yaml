# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 30_roll_table068
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/30_roll.stl, mass: 0.13, xy: [0.486, -0.032], yaw: 2.974, max_regions: 1}
environment: {kind: table, height: 0.675, distance: 0.296}
method: ellipsoid
