# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 38_roll_table078
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/38_roll.obj, mass: 0.171, xy: [0.487, 0.106], yaw: 6.169, max_regions: 1}
environment: {kind: table, height: 0.781, distance: 0.347}
method: ellipsoid
