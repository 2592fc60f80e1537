# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 32_roll_table056
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/32_roll.stl, mass: 0.064, xy: [0.537, 0.008], yaw: 3.561, max_regions: 1}
environment: {kind: table, height: 0.555, distance: 0.297}
method: ellipsoid
