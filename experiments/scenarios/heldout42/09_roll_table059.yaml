# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 09_roll_table059
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/09_roll.stl, mass: 0.265, xy: [0.49, -0.063], yaw: 5.23, max_regions: 1}
environment: {kind: table, height: 0.588, distance: 0.338}
method: ellipsoid
