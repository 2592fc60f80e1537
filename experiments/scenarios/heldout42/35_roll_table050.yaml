# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 35_roll_table050
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/35_roll.stl, mass: 0.263, xy: [0.494, 0.098], yaw: 3.764, max_regions: 1}
environment: {kind: table, height: 0.505, distance: 0.321}
method: ellipsoid
