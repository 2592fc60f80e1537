# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 21_prism3_table059
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/21_prism3.stl, mass: 0.086, xy: [0.456, -0.08], yaw: 6.14, max_regions: 1}
environment: {kind: table, height: 0.592, distance: 0.296}
method: ellipsoid
